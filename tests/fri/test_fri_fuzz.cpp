// Randomized corpus for the FRI decoders (always runs in ctest): mutations of valid datagrams of
// both versions and both directions. Nothing may crash (the sanitizer build checks leaks and
// overruns too), a rejected datagram leaves the output untouched, and the classes that must be
// rejected — oversize, bad CRC, a 2.7 frame cut short, the wrong identifier — always are.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "fri/fri_codec.hpp"
#include "fri_bytes.hpp"

namespace capek::fri {
namespace {

using testing::Bytes;

MonitorMessage sample_monitor(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-3, 3);
  MonitorMessage m;
  m.header = {kMonitorMessageId, static_cast<std::uint32_t>(rng()), static_cast<std::uint32_t>(rng())};
  m.has_connection = m.has_send_period = m.has_receive_multiplier = true;
  m.session = static_cast<SessionState>(rng() % 5);
  m.quality = static_cast<ConnectionQuality>(rng() % 4);
  m.send_period_ms = 1 + rng() % 10;
  m.receive_multiplier = 1 + rng() % 3;
  m.has_robot_info = m.has_safety = true;
  m.drive_count = 7;
  m.has_monitor_data = true;
  for (Joints* j : {&m.measured_q, &m.measured_tau, &m.commanded_tau, &m.external_tau, &m.ipo_q}) {
    j->present = rng() % 4 != 0;
    for (double& v : j->value) v = u(rng);
  }
  m.has_ipo = m.ipo_q.present;
  m.io_count = static_cast<std::uint8_t>(rng() % 4);
  for (int i = 0; i < m.io_count; ++i) m.io[i].set_name("Box.Signal" + std::to_string(i));
  return m;
}

CommandMessage sample_command(std::mt19937_64& rng) {
  CommandMessage c;
  c.header = {kCommandMessageId, static_cast<std::uint32_t>(rng()), static_cast<std::uint32_t>(rng())};
  c.has_command_data = true;
  c.q.present = true;
  c.tau.present = rng() % 2;
  c.has_wrench = rng() % 2;
  return c;
}

void mutate(Bytes& b, std::mt19937_64& rng) {
  const int kind = static_cast<int>(rng() % 6);
  const auto at = [&] { return b.empty() ? 0 : static_cast<std::size_t>(rng() % b.size()); };
  switch (kind) {
    case 0:  // bit flips
      for (int k = 0, n = 1 + static_cast<int>(rng() % 4); k < n && !b.empty(); ++k) b[at()] ^= 1u << (rng() % 8);
      break;
    case 1:  // truncation
      b.resize(at());
      break;
    case 2:  // random bytes overwritten
      for (int k = 0, n = 1 + static_cast<int>(rng() % 16); k < n && !b.empty(); ++k) b[at()] = rng() & 0xff;
      break;
    case 3:  // insertion
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(at()), 1 + rng() % 32, static_cast<std::uint8_t>(rng()));
      break;
    case 4:  // oversize
      b.resize(kMaxDatagram + 1 + rng() % 600, static_cast<std::uint8_t>(rng()));
      break;
    default:  // pure noise
      b.resize(rng() % 1600);
      for (auto& x : b) x = rng() & 0xff;
  }
}

template <class Msg>
void check_one(Version v, const Bytes& b) {
  Msg out;
  out.header.sequence = 0xdeadbeef;  // a sentinel: must survive any rejection
  Bytes copy = b;
  const bool ok = decode(v, copy, out);
  if (!ok) {
    EXPECT_EQ(out.header.sequence, 0xdeadbeefu);
    return;
  }
  EXPECT_LE(b.size(), kMaxDatagram);
  // What was accepted is a well-formed message: it re-encodes and decodes to the same bytes.
  Bytes again(kMaxDatagram);
  const std::size_t n = encode(v, out, again);
  ASSERT_GT(n, 0u);
  again.resize(n);
  Msg twice;
  ASSERT_TRUE(decode(v, again, twice));
  Bytes third(kMaxDatagram);
  third.resize(encode(v, twice, third));
  EXPECT_EQ(third, again);
}

TEST(FriFuzz, RandomMutationsNeverCrashNorLeakPartialState) {
  std::mt19937_64 rng(20261214);
  int accepted = 0, rejected = 0;
  for (int iter = 0; iter < 60000; ++iter) {
    const Version v = iter % 2 ? Version::V2_7 : Version::V1_15;
    Bytes b(kMaxDatagram);
    const bool monitor = (iter / 2) % 2 == 0;
    b.resize(monitor ? encode(v, sample_monitor(rng), b) : encode(v, sample_command(rng), b));
    ASSERT_FALSE(b.empty());
    mutate(b, rng);
    MonitorMessage probe_m;
    CommandMessage probe_c;
    const bool ok_m = decode(v, b, probe_m), ok_c = decode(v, b, probe_c);
    ok_m || ok_c ? ++accepted : ++rejected;
    if (b.size() > kMaxDatagram) {
      EXPECT_FALSE(ok_m || ok_c);
    }
    check_one<MonitorMessage>(v, b);
    check_one<CommandMessage>(v, b);
  }
  // Both outcomes occur, so the corpus exercises the decoders beyond their first check.
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(rejected, 1000);
}

TEST(FriFuzz, AnyCorruptionOfA27FrameIsRejected) {
  std::mt19937_64 rng(7);
  for (int iter = 0; iter < 20000; ++iter) {
    Bytes b(kMaxDatagram);
    b.resize(encode(Version::V2_7, sample_monitor(rng), b));
    const Bytes good = b;
    const int kind = iter % 3;
    if (kind == 0) {  // 1–3 bit flips anywhere: CRC-32 detects them, or the length no longer matches
      for (int k = 0, n = 1 + iter % 3; k < n; ++k) b[rng() % b.size()] ^= 1u << (rng() % 8);
    } else if (kind == 1) {  // cut short
      b.resize(rng() % b.size());
    } else {  // a byte added
      b.insert(b.begin() + static_cast<std::ptrdiff_t>(rng() % b.size()), static_cast<std::uint8_t>(rng()));
    }
    if (b == good) continue;
    MonitorMessage m;
    EXPECT_FALSE(decode(Version::V2_7, b, m)) << "iteration " << iter;
  }
}

TEST(FriFuzz, WrongIdentifierNeverDecodes) {
  std::mt19937_64 rng(11);
  for (int iter = 0; iter < 5000; ++iter) {
    const Version v = iter % 2 ? Version::V2_7 : Version::V1_15;
    MonitorMessage m = sample_monitor(rng);
    do {
      m.header.message_id = static_cast<std::uint32_t>(rng() % 4 ? rng() % 0x400000 : rng());
    } while (m.header.message_id == kMonitorMessageId);
    Bytes b(kMaxDatagram);
    b.resize(encode(v, m, b));
    MonitorMessage out;
    EXPECT_FALSE(decode(v, b, out));
  }
}

}  // namespace
}  // namespace capek::fri
