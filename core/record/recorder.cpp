#include "record/recorder.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

#include "fri/realtime.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace capek {
namespace {

// Rows formatted between looks at the clock and the stop flag: about a millisecond of work.
constexpr std::size_t kBatch = 256;

}  // namespace

Recorder::Recorder(RecorderOptions options) : options_(std::move(options)), ring_(options_.ring_capacity) {}

Recorder::~Recorder() {
  stop();
}

bool Recorder::start(const std::string& dir, bool controller_columns, RunMeta meta, Phrase* error) {
  const auto fail = [&](const Phrase& what) {
    set_error(what);
    if (error) *error = what;
    return false;
  };
  if (running_) {
    // Not through set_error: the recording under way has no problem of its own.
    if (error) *error = Phrase(CAPEK_PHRASE("recorder", "already recording to '%1'"), {dir_});
    return false;
  }
  {
    std::lock_guard lock(error_mutex_);
    error_ = {};
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return fail(Phrase(CAPEK_PHRASE("recorder", "cannot create directory '%1': %2"), {dir, ec.message()}));
  const std::string csv_path = options_.csv_path_override.empty()
                                   ? (std::filesystem::path(dir) / "samples.csv").string()
                                   : options_.csv_path_override;
  std::FILE* f = std::fopen(csv_path.c_str(), "wb");
  if (f == nullptr)
    return fail(Phrase(CAPEK_PHRASE("recorder", "cannot create '%1': %2"), {csv_path, std::strerror(errno)}));
  csv_path_ = csv_path;
  // CsvSampleWriter's block buffer holds whole lines; a stdio buffer behind it would split
  // a block at its own boundary, mid-row, and a crash would leave half a line.
  std::setvbuf(f, nullptr, _IONBF, 0);

  file_ = f;
  writer_ = std::make_unique<CsvSampleWriter>(f, controller_columns, options_.write_buffer_bytes);
  write_failed_ = false;
  published_rows_ = 0;
  producer_drops_.store(0, std::memory_order_relaxed);
  writer_drops_.store(0, std::memory_order_relaxed);
  samples_written_.store(0, std::memory_order_relaxed);
  bytes_written_.store(0, std::memory_order_relaxed);
  failed_.store(false, std::memory_order_relaxed);
  stop_requested_.store(false, std::memory_order_relaxed);
  dir_ = dir;
  meta_ = std::move(meta);
  if (meta_.start_time_utc.empty()) meta_.start_time_utc = iso8601_utc(std::chrono::system_clock::now());

  try {
    thread_ = std::thread(&Recorder::run, this);
  } catch (const std::system_error& e) {
    writer_.reset();
    std::fclose(file_);
    file_ = nullptr;
    return fail(Phrase(CAPEK_PHRASE("recorder", "cannot start the recorder thread: %1"), {e.what()}));
  }
  running_ = true;
  accepting_.store(true, std::memory_order_seq_cst);
  return true;
}

bool Recorder::push(const Sample& s) noexcept {
  // The in-flight count lets stop() wait out a push that saw `accepting_` just before it
  // was cleared, so that push's sample is still written and not left in the ring for the
  // next recording. Both sides use seq_cst (a Dekker pair): either this load sees false,
  // or stop()'s load of the count sees this increment.
  pushes_in_flight_.fetch_add(1, std::memory_order_seq_cst);
  bool pushed = false;
  if (accepting_.load(std::memory_order_seq_cst)) {
    pushed = !failed_.load(std::memory_order_relaxed) && ring_.try_push(s);
    // This thread is the only writer of the count: no read-modify-write needed.
    if (!pushed) producer_drops_.store(producer_drops_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  pushes_in_flight_.fetch_sub(1, std::memory_order_release);
  return pushed;
}

void Recorder::stop() {
  if (!running_) return;
  accepting_.store(false, std::memory_order_seq_cst);
  // A push takes nanoseconds; this waits longer only if its thread is preempted mid-push.
  while (pushes_in_flight_.load(std::memory_order_seq_cst) != 0) std::this_thread::yield();
  {
    // Under the mutex, so the writer cannot check the flag and then sleep through the notify.
    std::lock_guard lock(wake_mutex_);
    stop_requested_.store(true, std::memory_order_release);
  }
  wake_.notify_one();
  thread_.join();
  writer_.reset();
  running_ = false;
  write_meta();
}

Phrase Recorder::error() const {
  std::lock_guard lock(error_mutex_);
  return error_;
}

void Recorder::set_error(const Phrase& what) {
  std::lock_guard lock(error_mutex_);
  if (error_.empty()) error_ = what;  // the first one explains the rest
}

void Recorder::run() {
  fri::place_beside_loop();  // started from the loop's thread: not on its CPU, nor at its priority
  auto last_flush = std::chrono::steady_clock::now();
  for (;;) {
    // Read before draining: once stop() has set it, no push is in flight and the ring only
    // empties, so an empty drain after seeing it means everything has been written.
    const bool stopping = stop_requested_.load(std::memory_order_acquire);
    const std::size_t n = ring_.drain([this](const Sample& s) { consume(s); }, kBatch);
    publish_progress();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_flush >= options_.flush_interval) {
      flush_file();
      last_flush = now;
    }
    if (n != 0) continue;
    if (stopping) break;
    std::unique_lock lock(wake_mutex_);
    wake_.wait_for(lock, options_.idle_sleep, [this] { return stop_requested_.load(std::memory_order_relaxed); });
  }
  finish_file();
}

void Recorder::consume(const Sample& s) {
  if (!write_failed_) {
    if (writer_->write(s)) return;
    on_write_failure();
  }
  writer_drops_.store(writer_drops_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
}

void Recorder::on_write_failure() {
  write_failed_ = true;
  failed_.store(true, std::memory_order_relaxed);
  set_error(Phrase(CAPEK_PHRASE("recorder", "cannot write '%1': %2"), {csv_path_, writer_->error()}));
  // Rows the writer accepted into its buffer that never reached the file.
  const std::uint64_t stranded = writer_->rows_written() - writer_->rows_flushed();
  writer_drops_.store(writer_drops_.load(std::memory_order_relaxed) + stranded, std::memory_order_relaxed);
}

void Recorder::publish_progress(bool force) {
  // The writer hands a block to the file only every write_buffer_bytes, so ftell (a
  // system call on an unbuffered stream) runs once per block, not per row.
  const std::uint64_t rows = writer_->rows_flushed();
  if (rows == published_rows_ && !force) return;
  published_rows_ = rows;
  samples_written_.store(rows, std::memory_order_relaxed);
  const long pos = std::ftell(file_);
  if (pos >= 0) bytes_written_.store(static_cast<std::uint64_t>(pos), std::memory_order_relaxed);
}

void Recorder::flush_file() {
  if (write_failed_) return;
  if (!writer_->flush()) on_write_failure();
  publish_progress(/*force=*/true);  // the header reaches the file before any row does
}

void Recorder::finish_file() {
  if (!write_failed_ && !writer_->close()) on_write_failure();
  publish_progress(/*force=*/true);
  errno = 0;
#if defined(__unix__) || defined(__APPLE__)
  // The recording should survive a power cut once stop() returns. Only for a regular file:
  // a device or a pipe may refuse fsync without anything being wrong.
  struct stat st {};
  if (!write_failed_ && ::fstat(::fileno(file_), &st) == 0 && S_ISREG(st.st_mode) && ::fsync(::fileno(file_)) != 0) {
    set_error(Phrase(CAPEK_PHRASE("recorder", "cannot sync '%1': %2"), {csv_path_, std::strerror(errno)}));
  }
#endif
  if (std::fclose(file_) != 0)
    set_error(Phrase(CAPEK_PHRASE("recorder", "cannot close '%1': %2"), {csv_path_, std::strerror(errno)}));
  file_ = nullptr;
}

void Recorder::write_meta() {
  const std::string problem = to_string(error());
  RunMeta meta = meta_;
  // Ours first: meta_json keeps the first of a repeated key, and these counts are the truth.
  std::vector<std::pair<std::string, nlohmann::ordered_json>> extra = {
      {"samples", samples_written()},
      {"drops", drops()},
      {"bytes", bytes_written()},
      {"record_error", problem.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(problem)},
  };
  extra.insert(extra.end(), meta.extra.begin(), meta.extra.end());
  meta.extra = std::move(extra);
  std::string why;
  if (!write_text_file_atomically((std::filesystem::path(dir_) / "meta.json").string(), meta_json(meta), &why)) {
    set_error(why);
  }
}

}  // namespace capek
