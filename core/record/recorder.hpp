#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "record/csv_sample_writer.hpp"
#include "record/meta_json.hpp"
#include "record/sample.hpp"
#include "record/spsc_ring.hpp"

namespace capek {

struct RecorderOptions {
  // Samples the ring holds (rounded up to a power of two); allocated once, with the
  // Recorder. 2^16 Samples are 31 MiB (sizeof(Sample) == 504) and 65 s of cycles at
  // 1 kHz: room for the disk to stall that long before a sample is dropped.
  std::size_t ring_capacity = std::size_t{1} << 16;
  // The longest a written row stays in our buffer before it reaches the file, so a crash
  // or a reader watching the file is at most this far behind.
  std::chrono::milliseconds flush_interval{500};
  // How long the writer sleeps when the ring is empty; push() never wakes it, so this is
  // also how late a burst starts to be written.
  std::chrono::microseconds idle_sleep{2000};
  std::size_t write_buffer_bytes = CsvSampleWriter::kDefaultBufferBytes;
  // Writes the CSV here instead of DIR/samples.csv (meta.json stays in DIR). For tests
  // that need a device that fails, e.g. /dev/full.
  std::string csv_path_override;
};

// Lossless recording of the loop's Samples to DIR/samples.csv and DIR/meta.json
// (shared/docs/sample-format.md) on a thread of its own. The control loop calls push()
// every cycle; it copies the Sample into a lock-free ring and returns, never blocking,
// never allocating, never taking a lock, so disk latency cannot reach the cycle. A sample
// that does not fit is counted as a drop, not waited for.
//
// An I/O error (ENOSPC, EIO, …) is latched: error() says why, nothing more is written,
// every later push() returns false at once and counts a drop. So at any stop(), every
// push() made while recording is either in samples_written() or in drops().
//
// start() and stop() belong to one controlling thread; push() to one producer thread (it
// may be the same); the counters and error() may be read from any thread.
class Recorder {
 public:
  explicit Recorder(RecorderOptions options = {});
  ~Recorder();  // stop()

  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Creates `dir` (and its parents), creates DIR/samples.csv with its header and starts
  // the writer. The counters and error() restart from zero. `meta` is kept for stop(); an
  // empty start_time_utc is set to now. False, with `error` set, when already recording or
  // when the directory or the file cannot be created.
  bool start(const std::string& dir, bool controller_columns, RunMeta meta, Phrase* error);

  // Producer. True when the sample will be written; false when it is dropped (ring full,
  // or writing has failed), and when not recording (not counted then: nothing was lost).
  bool push(const Sample& s) noexcept;

  // Stops accepting samples, writes everything already pushed, closes the CSV and writes
  // meta.json with the counts ("samples", "drops", "bytes", "record_error") ahead of the
  // caller's extra members. A problem doing so is reported by error(). Idempotent.
  void stop();

  bool recording() const { return running_; }  // controlling thread
  // Rows handed to the file (a row still in our buffer is not counted yet).
  std::uint64_t samples_written() const { return samples_written_.load(std::memory_order_relaxed); }
  std::uint64_t drops() const {
    return producer_drops_.load(std::memory_order_relaxed) + writer_drops_.load(std::memory_order_relaxed);
  }
  // Bytes of the CSV handed to the file, header included.
  std::uint64_t bytes_written() const { return bytes_written_.load(std::memory_order_relaxed); }
  // The first problem since start(), or empty: to_string() for the English (meta.json, the CLI),
  // the console in its language (the paths and the system's texts verbatim inside it).
  Phrase error() const;
  std::size_t ring_capacity() const { return ring_.capacity(); }

 private:
  void run();  // the writer thread
  void consume(const Sample& s);
  void flush_file();
  void finish_file();
  void on_write_failure();
  void publish_progress(bool force = false);
  void set_error(const Phrase& what);
  void write_meta();

  const RecorderOptions options_;
  SpscRing<Sample> ring_;

  // Controlling thread; handed to the writer thread by start() and back by join().
  bool running_ = false;
  std::string dir_;
  std::string csv_path_;
  RunMeta meta_;
  std::thread thread_;

  // Writer thread while running.
  std::FILE* file_ = nullptr;
  std::unique_ptr<CsvSampleWriter> writer_;
  bool write_failed_ = false;
  std::uint64_t published_rows_ = 0;

  // Written by the producer on every push: a line of their own.
  alignas(64) std::atomic<std::uint32_t> pushes_in_flight_{0};
  std::atomic<std::uint64_t> producer_drops_{0};

  // Read by the producer on every push, written rarely.
  alignas(64) std::atomic<bool> accepting_{false};
  std::atomic<bool> failed_{false};

  // Written by the writer thread.
  alignas(64) std::atomic<std::uint64_t> samples_written_{0};
  std::atomic<std::uint64_t> bytes_written_{0};
  std::atomic<std::uint64_t> writer_drops_{0};
  std::atomic<bool> stop_requested_{false};

  std::mutex wake_mutex_;
  std::condition_variable wake_;
  mutable std::mutex error_mutex_;
  Phrase error_;
};

}  // namespace capek
