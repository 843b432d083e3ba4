// capek-bench open: the replay's reading of a one-hour record (issue 16). Writes a 1 kHz record
// of the full column set, then opens it in child processes, each measured alone (its own peak RSS
// from wait4): the replay's path (load_recording: streamed, the drawn columns as floats, in parts
// on the machine's cores, and in one thread) against
// a plain read of the whole table as doubles (read_csv_file) and a bare scan of the bytes.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "bench.hpp"
#include "bench_common.hpp"
#include "record/csv_reader.hpp"
#include "record/csv_sample_writer.hpp"
#include "record/recording.hpp"
#include "util/json.hpp"

namespace capek::bench {
namespace {

struct Measured {
  double seconds = 0;
  double peak_rss_mb = 0;
  double rows = 0;
};

// Runs `work` in a child; its result (rows) and time come back through a pipe, its peak RSS from wait4.
Measured in_child(const std::function<double()>& work) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    const auto start = Clock::now();
    double out[2];
    out[1] = work();
    out[0] = elapsed_ns(start, Clock::now()) * 1e-9;
    const ssize_t n = write(fds[1], out, sizeof out);
    _exit(n == sizeof out ? 0 : 1);
  }
  close(fds[1]);
  double in[2] = {0, 0};
  const ssize_t n = read(fds[0], in, sizeof in);
  close(fds[0]);
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (n != sizeof in || !WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error("a measured child failed");
  return {in[0], static_cast<double>(usage.ru_maxrss) / 1024.0, in[1]};
}

void write_record(const std::string& path, std::int64_t rows) {
  CsvSampleWriter w(path, true, std::size_t{1} << 20);
  Sample s;
  for (std::int64_t i = 0; i < rows; ++i) {
    // A slow motion with noise-like digits: every value has its 15–17 significant digits, as a
    // real record's do.
    s.t_s = static_cast<double>(i) * 1e-3;
    for (int j = 0; j < 7; ++j) {
      const double a = std::sin(0.1 * s.t_s + j);
      s.q_rad[j] = 0.5 * a;
      s.qc_rad[j] = 0.5 * a + 1e-5 * std::cos(37.0 * s.t_s + j);
      s.tau_m_nm[j] = 20 * a + std::sin(97.0 * s.t_s * (j + 1));
      s.tau_c_nm[j] = 20 * a;
      s.tau_ext_nm[j] = s.tau_m_nm[j] - s.tau_c_nm[j];
    }
    for (int j = 0; j < 6; ++j) {
      s.wrench_raw[j] = 3 * std::sin(13.0 * s.t_s + j);
      s.wrench_ctrl[j] = 0.9 * s.wrench_raw[j];
      s.deflection[j] = 1e-3 * s.wrench_ctrl[j];
    }
    for (int j = 0; j < 3; ++j) {
      s.flange_p_m[j] = 0.4 + 0.1 * std::sin(0.2 * s.t_s + j);
      s.reference_p_m[j] = s.flange_p_m[j] - s.deflection[j];
    }
    s.brush_on = (i / 60000) % 2 == 1;
    if (!w.write(s)) throw std::runtime_error("cannot write " + path + ": " + to_string(w.error()));
  }
  if (!w.close()) throw std::runtime_error("cannot write " + path + ": " + to_string(w.error()));
}

}  // namespace

int run_open(const std::vector<std::string>& args) {
  std::int64_t rows = 3'600'000;  // an hour at 1 kHz
  bool json = false, keep_file = false;
  std::string dir;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--json")
      json = true;
    else if (a == "--keep")
      keep_file = true;
    else if (a == "--rows")
      rows = parse_integer(a, option_value(args, i), 1, 100'000'000);
    else if (a == "--dir")
      dir = option_value(args, i);
    else
      throw UsageError("unknown argument '" + a + "' (usage: capek-bench open [--rows N] [--dir D] [--keep] [--json])");
  }
  namespace fs = std::filesystem;
  const fs::path folder = dir.empty() ? fs::temp_directory_path() / ("capek_bench_open_" + std::to_string(getpid())) : fs::path(dir);
  fs::create_directories(folder);
  const std::string path = (folder / "samples.csv").string();
  const auto w0 = Clock::now();
  write_record(path, rows);
  const double write_s = elapsed_ns(w0, Clock::now()) * 1e-9;
  const double file_mb = static_cast<double>(fs::file_size(path)) / 1e6;

  const Measured idle = in_child([] { return 0.0; });
  const Measured scan = in_child([&] {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    std::string buffer(std::size_t{1} << 20, '\0');
    double lines = 0;
    for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0;)
      for (const char* p = buffer.data(); (p = static_cast<const char*>(std::memchr(p, '\n', n - (p - buffer.data()))));)
        ++lines, ++p;
    std::fclose(f);
    return lines - 1;
  });
  const Measured plain = in_child([&] {
    const CsvTable t = read_csv_file(path);
    if (!t.ok()) throw std::runtime_error(t.error);
    return static_cast<double>(t.rows());
  });
  const Measured replay_one = in_child([&] {
    RecordingLoadOptions o;
    o.threads = 1;
    const Recording r = load_recording(path, o);
    if (!r.error.empty()) throw std::runtime_error(r.error);
    return static_cast<double>(r.rows());
  });
  const Measured replay = in_child([&] {
    RecordingLoadOptions o;
    double last = 0;
    o.progress = [&](double f) {  // as the replay's loader reports it
      last = f;
      return true;
    };
    const Recording r = load_recording(path, o);
    if (!r.error.empty()) throw std::runtime_error(r.error);
    keep(last);
    return static_cast<double>(r.rows());
  });
  if (!keep_file) fs::remove_all(folder);

  const double time_ratio = replay.seconds / plain.seconds;
  const double rss_ratio = replay.peak_rss_mb / plain.peak_rss_mb;
  if (json) {
    std::printf("%s\n", json_text({{"rows", rows},
                                   {"file_mb", round_to(file_mb, 0)},
                                   {"write_s", round_to(write_s, 2)},
                                   {"replay_open_s", round_to(replay.seconds, 2)},
                                   {"replay_peak_rss_mb", round_to(replay.peak_rss_mb, 0)},
                                   {"replay_one_thread_s", round_to(replay_one.seconds, 2)},
                                   {"replay_one_thread_peak_rss_mb", round_to(replay_one.peak_rss_mb, 0)},
                                   {"threads", std::min(4u, std::thread::hardware_concurrency())},
                                   {"plain_read_s", round_to(plain.seconds, 2)},
                                   {"plain_read_peak_rss_mb", round_to(plain.peak_rss_mb, 0)},
                                   {"scan_s", round_to(scan.seconds, 2)},
                                   {"idle_child_rss_mb", round_to(idle.peak_rss_mb, 0)},
                                   {"open_time_ratio_to_plain_read", round_to(time_ratio, 2)},
                                   {"peak_rss_ratio_to_plain_read", round_to(rss_ratio, 3)}})
                          .c_str());
  } else {
    std::printf(
        "record: %lld rows, %.0f MB of CSV (written in %.1f s; read back from the page cache)\n"
        "replay open (load_recording, %u threads): %.2f s, peak RSS %.0f MB\n"
        "replay open in one thread: %.2f s, peak RSS %.0f MB\n"
        "plain read (read_csv_file, all columns as doubles): %.2f s, peak RSS %.0f MB\n"
        "bare scan of the bytes: %.2f s; an idle child: %.0f MB\n"
        "replay / plain read: time %.2f, peak RSS %.3f\n",
        static_cast<long long>(rows), file_mb, write_s, std::min(4u, std::thread::hardware_concurrency()), replay.seconds,
        replay.peak_rss_mb, replay_one.seconds, replay_one.peak_rss_mb, plain.seconds,
        plain.peak_rss_mb, scan.seconds, idle.peak_rss_mb, time_ratio, rss_ratio);
  }
  return 0;
}

}  // namespace capek::bench
