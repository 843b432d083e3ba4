#pragma once
// A program started in the background (tests_support/process.hpp runs one to completion):
// stdout and stderr go to files read after it exits, so a test can signal it meanwhile.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace capek::fri::testing {

class ChildProcess {
 public:
  ChildProcess(const std::string& program, const std::vector<std::string>& args) {
    char out_t[] = "/tmp/capek-fri-outXXXXXX", err_t[] = "/tmp/capek-fri-errXXXXXX";
    const int out_fd = mkstemp(out_t), err_fd = mkstemp(err_t);
    out_path_ = out_t;
    err_path_ = err_t;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out_fd, 1);
      dup2(err_fd, 2);
      std::vector<char*> argv{const_cast<char*>(program.c_str())};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(program.c_str(), argv.data());
      _exit(127);
    }
    close(out_fd);
    close(err_fd);
  }
  ~ChildProcess() {
    if (pid_ > 0 && !waited_) {
      kill(pid_, SIGKILL);
      wait();
    }
    std::remove(out_path_.c_str());
    std::remove(err_path_.c_str());
  }
  void signal(int sig) { kill(pid_, sig); }
  // The exit code, −1 if it did not exit normally.
  int wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    waited_ = true;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::string out() const { return read(out_path_); }
  std::string err() const { return read(err_path_); }

 private:
  static std::string read(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  pid_t pid_ = -1;
  bool waited_ = false;
  std::string out_path_, err_path_;
};

}  // namespace capek::fri::testing
