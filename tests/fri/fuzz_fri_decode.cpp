// libFuzzer target for the FRI decoders (built only with clang: -DCAPEK_FRI_FUZZER=ON).
// Every input is decoded as both messages in both versions; whatever decodes must encode again.
#include <cstddef>
#include <cstdint>

#include "fri/fri_codec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace capek::fri;
  for (Version v : {Version::V1_15, Version::V2_7}) {
    MonitorMessage m;
    CommandMessage c;
    std::uint8_t out[kMaxDatagram];
    if (decode(v, {data, size}, m) && encode(v, m, out) == 0) __builtin_trap();
    if (decode(v, {data, size}, c) && encode(v, c, out) == 0) __builtin_trap();
  }
  return 0;
}
