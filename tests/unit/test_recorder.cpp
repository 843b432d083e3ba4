#include <gtest/gtest.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "record/csv_sample_writer.hpp"
#include "record/meta_json.hpp"
#include "record/recorder.hpp"
#include "record/sample.hpp"
#include "record/spsc_ring.hpp"
#include "util/json.hpp"
#include "util/text_file.hpp"
#include "temp_dir.hpp"

namespace capek {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// ---------------------------------------------------------------------------------------
// SpscRing

TEST(SpscRing, CapacityIsAPowerOfTwo) {
  EXPECT_EQ(SpscRing<int>(0).capacity(), 1u);
  EXPECT_EQ(SpscRing<int>(1).capacity(), 1u);
  EXPECT_EQ(SpscRing<int>(5).capacity(), 8u);
  EXPECT_EQ(SpscRing<int>(1024).capacity(), 1024u);
  EXPECT_EQ(SpscRing<int>(1025).capacity(), 2048u);
  EXPECT_THROW(SpscRing<int>(std::numeric_limits<std::size_t>::max()), std::length_error);
  EXPECT_THROW(SpscRing<int>(std::numeric_limits<std::size_t>::max() / 4), std::length_error);
}

TEST(SpscRing, FullAndEmpty) {
  SpscRing<int> ring(4);
  int out = -1;
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(out, -1);  // untouched
  EXPECT_EQ(ring.size_approx(), 0u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(ring.try_push(i)) << i;  // every slot is usable
  EXPECT_FALSE(ring.try_push(99));
  EXPECT_EQ(ring.size_approx(), 4u);
  ASSERT_TRUE(ring.try_pop(out));
  EXPECT_EQ(out, 0);
  EXPECT_TRUE(ring.try_push(4));  // one slot freed, one slot usable
  EXPECT_FALSE(ring.try_push(99));
  for (int i = 1; i <= 4; ++i) {
    ASSERT_TRUE(ring.try_pop(out));
    EXPECT_EQ(out, i);
  }
  EXPECT_FALSE(ring.try_pop(out));
  EXPECT_EQ(ring.size_approx(), 0u);
}

TEST(SpscRing, CapacityOneAlternates) {
  SpscRing<int> ring(1);
  int out = 0;
  for (int i = 0; i < 10; ++i) {
    ASSERT_TRUE(ring.try_push(i));
    ASSERT_FALSE(ring.try_push(i));
    ASSERT_TRUE(ring.try_pop(out));
    ASSERT_EQ(out, i);
    ASSERT_FALSE(ring.try_pop(out));
  }
}

TEST(SpscRing, WrapsAroundManyLapsInOrder) {
  SpscRing<int> ring(8);
  int next_in = 0;
  int next_out = 0;
  // Uneven batches so the positions cross the end of the storage at every offset.
  for (int lap = 0; lap < 1000; ++lap) {
    const int in = 1 + lap % 4;  // at most 4 in, with at most 4 left: never full
    for (int k = 0; k < in; ++k) ASSERT_TRUE(ring.try_push(next_in++));
    const int out_n = 1 + (lap * 5) % in;
    for (int k = 0; k < out_n; ++k) {
      int v = -1;
      ASSERT_TRUE(ring.try_pop(v));
      ASSERT_EQ(v, next_out++);
    }
    while (ring.size_approx() > 4) {
      int v = -1;
      ASSERT_TRUE(ring.try_pop(v));
      ASSERT_EQ(v, next_out++);
    }
  }
  int v = -1;
  while (ring.try_pop(v)) ASSERT_EQ(v, next_out++);
  EXPECT_EQ(next_out, next_in);
}

TEST(SpscRing, DrainTakesAtMostMaxInOrder) {
  SpscRing<int> ring(16);
  EXPECT_EQ(ring.drain([](const int&) { FAIL(); }, 10), 0u);
  for (int i = 0; i < 12; ++i) ASSERT_TRUE(ring.try_push(i));
  std::vector<int> seen;
  EXPECT_EQ(ring.drain([&](const int& v) { seen.push_back(v); }, 5), 5u);
  EXPECT_EQ(ring.size_approx(), 7u);
  for (int i = 12; i < 20; ++i) ASSERT_TRUE(ring.try_push(i));  // wraps
  EXPECT_EQ(ring.drain([&](const int& v) { seen.push_back(v); }), 15u);
  ASSERT_EQ(seen.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(seen[static_cast<std::size_t>(i)], i);
  EXPECT_EQ(ring.size_approx(), 0u);
}

TEST(SpscRing, DrainLeavesTheElementWhoseCallbackThrows) {
  SpscRing<int> ring(8);
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(ring.try_push(i));
  EXPECT_THROW(ring.drain([](const int& v) {
    if (v == 2) throw std::runtime_error("stop");
  }),
               std::runtime_error);
  int v = -1;
  ASSERT_TRUE(ring.try_pop(v));
  EXPECT_EQ(v, 2);
}

// Two words that must travel together: a consumer that saw the position before the slot's
// contents (a missing release/acquire) would see a mismatched pair.
struct Item {
  std::uint64_t seq = 0;
  std::uint64_t check = 0;
};

// Waiting for the other side: spin, then yield, then sleep. On a machine with more runnable
// threads than cores, yield alone lets a busy neighbour keep the core for its whole slice,
// turn after turn (seconds per million items); a thread waking from a sleep is scheduled
// promptly.
void back_off(unsigned spins) {
  if (spins < 64) return;
  if (spins < 128) {
    std::this_thread::yield();
  } else {
    std::this_thread::sleep_for(std::chrono::microseconds(20));
  }
}

TEST(SpscRing, TwoThreadsTenMillionInOrder) {
  constexpr std::uint64_t kCount = 10'000'000;
  SpscRing<Item> ring(std::size_t{1} << 16);
  const auto deadline = Clock::now() + std::chrono::seconds(60);  // a hang fails, not blocks
  std::atomic<bool> timed_out{false};
  std::uint64_t producer_full = 0;

  std::thread producer([&] {
    for (std::uint64_t i = 0; i < kCount; ++i) {
      const Item item{i, ~i * 0x9E3779B97F4A7C15ull};
      for (unsigned spins = 0; !ring.try_push(item); ++spins) {
        ++producer_full;
        back_off(spins);
        if ((spins & 255) == 255 && Clock::now() > deadline) {
          timed_out = true;
          return;
        }
      }
    }
  });

  std::uint64_t expected = 0;
  std::uint64_t mismatches = 0;
  Item item;
  for (unsigned spins = 0; expected < kCount && !timed_out;) {
    if (ring.try_pop(item)) {
      if (item.seq != expected || item.check != ~item.seq * 0x9E3779B97F4A7C15ull) ++mismatches;
      ++expected;
      spins = 0;
    } else {
      back_off(spins++);
      if ((spins & 255) == 255 && Clock::now() > deadline) break;
    }
  }
  producer.join();
  ASSERT_FALSE(timed_out);
  EXPECT_EQ(expected, kCount);
  EXPECT_EQ(mismatches, 0u);
  EXPECT_FALSE(ring.try_pop(item));
  RecordProperty("producer_found_full", std::to_string(producer_full));
}

// ---------------------------------------------------------------------------------------
// Recorder

// A fresh directory per test, removed afterwards.
using test::TempDir;

std::string header_line(bool controller_columns) {
  std::string line;
  for (const auto& name : CsvSampleWriter::header(controller_columns)) {
    if (!line.empty()) line += ',';
    line += name;
  }
  return line;
}

// Mostly zeros, so a million rows stay around 100 MB; t_s is the index, so the order of
// the rows can be checked from the file.
Sample make_sample(std::uint64_t i) {
  Sample s;
  s.t_s = static_cast<double>(i);
  s.q_rad[0] = 0.5;
  s.fault = static_cast<std::uint16_t>(i % 3);
  s.reference_p_m.z() = 0.25;
  return s;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  for (std::size_t nl = text.find('\n'); nl != std::string::npos; nl = text.find('\n', begin)) {
    lines.push_back(text.substr(begin, nl - begin));
    begin = nl + 1;
  }
  if (begin != text.size()) lines.push_back(text.substr(begin) + "<no newline>");
  return lines;
}

// The row's t_s, which make_sample sets to the index. Parsed as a double: the shortest
// form of 100000 is "1e+05".
std::uint64_t index_of(const std::string& line) {
  double t = -1;
  std::from_chars(line.data(), line.data() + line.size(), t);
  return static_cast<std::uint64_t>(t);
}

std::size_t fields_in(const std::string& line) {
  std::size_t n = 1;
  for (char c : line) n += c == ',';
  return n;
}

TEST(Recorder, MillionSamplesAtFullSpeedWithoutDrops) {
  constexpr std::uint64_t kCount = 1'000'000;
  // The producer fills the ring ~50x faster than rows can be formatted, so without
  // throttling it nothing smaller than the whole burst is drop-free whatever the
  // scheduler does: 2^20 Samples, 496 MiB, allocated (and touched) once.
  RecorderOptions options;
  options.ring_capacity = std::size_t{1} << 20;
  const auto t_alloc = Clock::now();
  Recorder recorder(options);
  RecordProperty("ring_alloc_ms",
                 std::to_string(std::chrono::duration<double, std::milli>(Clock::now() - t_alloc).count()));
  TempDir dir;
  Phrase error;
  ASSERT_TRUE(recorder.start(dir.str(), false, RunMeta{}, &error)) << to_string(error);

  std::uint64_t rejected = 0;
  const auto t0 = Clock::now();
  for (std::uint64_t i = 0; i < kCount; ++i) rejected += !recorder.push(make_sample(i));
  const auto t1 = Clock::now();
  recorder.stop();
  const auto t2 = Clock::now();
  RecordProperty("push_ns_per_sample",
                 std::to_string(std::chrono::duration<double, std::nano>(t1 - t0).count() / kCount));
  RecordProperty("stop_ms", std::to_string(std::chrono::duration<double, std::milli>(t2 - t1).count()));

  EXPECT_EQ(rejected, 0u);
  EXPECT_EQ(recorder.drops(), 0u);
  EXPECT_EQ(recorder.samples_written(), kCount);
  EXPECT_EQ(to_string(recorder.error()), "");
  EXPECT_EQ(recorder.bytes_written(), fs::file_size(dir.file("samples.csv")));

  std::ifstream in(dir.file("samples.csv"), std::ios::binary);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, header_line(false));
  const std::size_t columns = CsvSampleWriter::header(false).size();
  std::uint64_t rows = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t bad_width = 0;
  while (std::getline(in, line)) {
    out_of_order += index_of(line) != rows;
    bad_width += fields_in(line) != columns;
    ++rows;
  }
  RecordProperty("verify_ms", std::to_string(std::chrono::duration<double, std::milli>(Clock::now() - t2).count()));
  EXPECT_EQ(rows, kCount);
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(bad_width, 0u);
}

TEST(Recorder, FlushesWithoutStop) {
  Recorder recorder;  // default flush interval
  TempDir dir;
  Phrase error;
  ASSERT_TRUE(recorder.start(dir.str(), true, RunMeta{}, &error)) << to_string(error);
  for (std::uint64_t i = 0; i < 100; ++i) ASSERT_TRUE(recorder.push(make_sample(i)));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));

  const auto text = read_text_file(dir.file("samples.csv"));
  ASSERT_TRUE(text);
  ASSERT_FALSE(text->empty());
  EXPECT_EQ(text->back(), '\n');  // whole lines only
  const auto lines = lines_of(*text);
  ASSERT_EQ(lines.size(), 101u);
  EXPECT_EQ(lines[0], header_line(true));
  EXPECT_EQ(lines[100].substr(0, 3), "99,");
  EXPECT_EQ(recorder.samples_written(), 100u);
  EXPECT_EQ(recorder.bytes_written(), text->size());
  recorder.stop();
  EXPECT_EQ(to_string(recorder.error()), "");
}

TEST(Recorder, DiskFullIsReportedAndPushKeepsReturning) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  RecorderOptions options;
  options.csv_path_override = "/dev/full";  // every write fails with ENOSPC
  options.ring_capacity = 1024;
  Recorder recorder(options);
  TempDir dir;
  Phrase error;
  ASSERT_TRUE(recorder.start(dir.str(), false, RunMeta{}, &error)) << to_string(error);

  std::uint64_t pushes = 0;
  std::uint64_t accepted = 0;
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  while (to_string(recorder.error()).empty() && Clock::now() < deadline) {
    accepted += recorder.push(make_sample(pushes++));
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  ASSERT_NE(to_string(recorder.error()), "");
  EXPECT_NE(to_string(recorder.error()).find("/dev/full"), std::string::npos) << to_string(recorder.error());

  // Once the failure is latched, a push is refused without waiting for anything.
  constexpr int kMore = 100'000;
  const auto t0 = Clock::now();
  int refused = 0;
  for (int i = 0; i < kMore; ++i) refused += !recorder.push(make_sample(pushes++));
  const auto elapsed = Clock::now() - t0;
  EXPECT_EQ(refused, kMore);
  EXPECT_LT(elapsed, std::chrono::seconds(2));  // ~ns each; only a hang would fail this

  recorder.stop();
  EXPECT_NE(to_string(recorder.error()), "");
  EXPECT_EQ(recorder.samples_written(), 0u);
  EXPECT_EQ(recorder.samples_written() + recorder.drops(), pushes);  // every push accounted for
  EXPECT_GE(recorder.drops(), accepted);

  const auto meta_text = read_text_file(dir.file("meta.json"));
  ASSERT_TRUE(meta_text);
  std::string why;
  const auto meta = parse_json(*meta_text, "meta.json", &why);
  ASSERT_TRUE(meta) << why;
  ASSERT_TRUE(meta->at("record_error").is_string());
  EXPECT_EQ(meta->at("record_error"), to_string(recorder.error()));
  EXPECT_EQ(meta->at("drops").get<std::uint64_t>(), pushes);
}

TEST(Recorder, StartFailsWhenTheDirectoryCannotBeCreated) {
  TempDir dir;
  std::ofstream(dir.file("plain_file")) << "x";
  Recorder recorder;
  Phrase error;
  EXPECT_FALSE(recorder.start(dir.file("plain_file") + "/sub", false, RunMeta{}, &error));
  EXPECT_NE(to_string(error), "");
  EXPECT_FALSE(recorder.recording());
  EXPECT_FALSE(recorder.push(Sample{}));
  EXPECT_EQ(recorder.drops(), 0u);  // not recording: nothing was lost
  recorder.stop();                  // harmless
}

TEST(Recorder, MetaJsonWrittenOnStopWithCounts) {
  TempDir dir;
  RunMeta meta;
  meta.program_version = "9.9.9-test";
  meta.period_s = 0.001;
  meta.extra = {{"custom", {{"a", 1}}}, {"samples", "the caller's, overridden"}};
  Recorder recorder;
  Phrase error;
  ASSERT_TRUE(recorder.start(dir.str(), true, meta, &error)) << to_string(error);
  EXPECT_TRUE(recorder.recording());
  EXPECT_FALSE(recorder.start(dir.str(), true, meta, &error));  // one recording at a time
  EXPECT_NE(to_string(error), "");
  for (std::uint64_t i = 0; i < 10; ++i) ASSERT_TRUE(recorder.push(make_sample(i)));
  recorder.stop();
  recorder.stop();  // idempotent
  EXPECT_FALSE(recorder.recording());
  EXPECT_FALSE(recorder.push(Sample{}));

  const auto text = read_text_file(dir.file("meta.json"));
  ASSERT_TRUE(text);
  std::string why;
  const auto doc = parse_json(*text, "meta.json", &why);
  ASSERT_TRUE(doc) << why;
  const nlohmann::ordered_json& m = *doc;
  ASSERT_TRUE(m.at("samples").is_number_unsigned()) << *text;
  EXPECT_EQ(m.at("samples").get<std::uint64_t>(), 10u);
  ASSERT_TRUE(m.at("drops").is_number_unsigned());
  EXPECT_EQ(m.at("drops").get<std::uint64_t>(), 0u);
  ASSERT_TRUE(m.at("bytes").is_number_unsigned());
  EXPECT_EQ(m.at("bytes").get<std::uint64_t>(), fs::file_size(dir.file("samples.csv")));
  EXPECT_TRUE(m.at("record_error").is_null());
  EXPECT_EQ(m.at("program_version"), "9.9.9-test");
  EXPECT_FALSE(m.at("start_time_utc").get<std::string>().empty());  // filled in by start()
  EXPECT_EQ(m.at("custom").at("a").get<double>(), 1.0);
  // The caller's "samples" was dropped, and said so.
  EXPECT_EQ(m.at("meta_warnings"), nlohmann::ordered_json::array({"duplicate member 'samples' dropped"}));

  const auto csv = read_text_file(dir.file("samples.csv"));
  ASSERT_TRUE(csv);
  const auto lines = lines_of(*csv);
  ASSERT_EQ(lines.size(), 11u);
  for (const auto& l : lines) EXPECT_EQ(fields_in(l), CsvSampleWriter::header(true).size()) << l;
}

TEST(Recorder, CountsDropsWhenTheRingIsFull) {
  RecorderOptions options;
  options.ring_capacity = 16;
  options.idle_sleep = std::chrono::milliseconds(200);  // the writer is asleep during the burst
  Recorder recorder(options);
  TempDir dir;
  Phrase error;
  ASSERT_TRUE(recorder.start(dir.str(), false, RunMeta{}, &error)) << to_string(error);
  std::uint64_t refused = 0;
  constexpr std::uint64_t kCount = 1000;
  for (std::uint64_t i = 0; i < kCount; ++i) refused += !recorder.push(make_sample(i));
  recorder.stop();  // wakes the writer at once
  EXPECT_GT(refused, 0u);
  EXPECT_EQ(recorder.drops(), refused);
  EXPECT_EQ(recorder.samples_written() + recorder.drops(), kCount);
  const auto csv = read_text_file(dir.file("samples.csv"));
  ASSERT_TRUE(csv);
  EXPECT_EQ(lines_of(*csv).size(), recorder.samples_written() + 1);
}

// stop() from another thread while the producer is mid-stream: every push that returned
// true is in the file, in order, and nothing lingers for the next recording.
TEST(Recorder, StopWhileTheProducerRuns) {
  RecorderOptions options;
  options.ring_capacity = 4096;
  Recorder recorder(options);
  for (int round = 0; round < 2; ++round) {
    TempDir dir;
    Phrase error;
    ASSERT_TRUE(recorder.start(dir.str(), false, RunMeta{}, &error)) << to_string(error);
    std::atomic<bool> quit{false};
    std::uint64_t accepted = 0;
    std::vector<std::uint64_t> accepted_t;
    accepted_t.reserve(1 << 20);
    std::thread producer([&] {
      for (std::uint64_t i = 0; !quit.load(std::memory_order_relaxed); ++i) {
        if (recorder.push(make_sample(i))) {
          ++accepted;
          if (accepted_t.size() < accepted_t.capacity()) accepted_t.push_back(i);
        }
        if (i % 64 == 0) std::this_thread::yield();  // leave the writer some CPU
      }
    });
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    recorder.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // pushes after stop()
    quit = true;
    producer.join();

    EXPECT_EQ(to_string(recorder.error()), "");
    EXPECT_GT(accepted, 0u);
    EXPECT_EQ(recorder.samples_written(), accepted);
    std::ifstream in(dir.file("samples.csv"), std::ios::binary);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    std::size_t k = 0;
    std::uint64_t mismatched = 0;
    while (std::getline(in, line)) {
      if (k < accepted_t.size()) mismatched += index_of(line) != accepted_t[k];
      ++k;
    }
    EXPECT_EQ(k, accepted);
    EXPECT_EQ(mismatched, 0u);
  }
}

}  // namespace
}  // namespace capek
