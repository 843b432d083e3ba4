#pragma once
#include <QObject>
#include <QTimer>
#include <atomic>
#include <memory>
#include <thread>

#include "replay_data.hpp"

namespace capek::console {

// Opens a recording off the GUI thread (an hour at 1 kHz is gigabytes of text), so the live
// console keeps drawing and the stop button keeps working. Reports the fraction read a few times
// a second, then loaded() on the GUI thread. One load at a time; a new start() cancels the last.
class ReplayLoader : public QObject {
  Q_OBJECT
 public:
  explicit ReplayLoader(QObject* parent = nullptr);
  ~ReplayLoader() override;  // cancels and joins a running load
  void start(const QString& path);
  void cancel();
  bool busy() const { return thread_.joinable() && !done_; }

 Q_SIGNALS:
  void progress(double fraction);
  void loaded(std::shared_ptr<capek::console::LoadedRecording> recording);

 private:
  void join();
  std::thread thread_;
  std::atomic<bool> cancel_{false}, done_{false};
  std::atomic<double> fraction_{0};
  QTimer poll_;
  int generation_ = 0;
};

}  // namespace capek::console

Q_DECLARE_METATYPE(std::shared_ptr<capek::console::LoadedRecording>)
