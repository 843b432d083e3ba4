#include "replay_loader.hpp"

#include <QMetaObject>

namespace capek::console {

ReplayLoader::ReplayLoader(QObject* parent) : QObject(parent) {
  qRegisterMetaType<std::shared_ptr<capek::console::LoadedRecording>>();
  poll_.setInterval(100);
  connect(&poll_, &QTimer::timeout, this, [this] { Q_EMIT progress(fraction_.load()); });
}

ReplayLoader::~ReplayLoader() {
  cancel();
}

void ReplayLoader::join() {
  if (thread_.joinable()) thread_.join();
}

void ReplayLoader::cancel() {
  cancel_ = true;
  join();
  poll_.stop();
}

void ReplayLoader::start(const QString& path) {
  cancel();
  cancel_ = false;
  done_ = false;
  fraction_ = 0;
  const int generation = ++generation_;
  poll_.start();
  thread_ = std::thread([this, path, generation] {
    auto r = load_replay(path, [this](double f) {
      fraction_ = f;
      return !cancel_.load();
    });
    done_ = true;
    if (cancel_) return;  // the window is going, or another file was asked for
    // Queued to the GUI thread; `this` outlives the thread (the destructor joins it).
    QMetaObject::invokeMethod(
        this,
        [this, r, generation] {
          if (generation != generation_) return;
          join();
          poll_.stop();
          Q_EMIT progress(1);
          Q_EMIT loaded(r);
        },
        Qt::QueuedConnection);
  });
}

}  // namespace capek::console
