#pragma once
// FRI messages ↔ datagrams (nanopb, generated at build time from fri1.proto / fri2.proto).
// Decoding is bounded and all-or-nothing: a datagram that is oversize, truncated, malformed,
// framed wrongly, has a bad CRC, the wrong identifier, an enumeration value FRI does not define
// or a joint array of other than 7 values yields false and leaves `out` untouched.
// No heap, no exceptions; safe to call from the cycle.
#include <cstddef>
#include <cstdint>
#include <span>

#include "fri/fri_messages.hpp"

namespace capek::fri {

// Bytes written into `out` (at most kMaxDatagram), or 0 when the message cannot be encoded
// (does not fit, a string too long, a bad count); `error`, if given, says why.
std::size_t encode(Version v, const MonitorMessage& m, std::span<std::uint8_t> out, const char** error = nullptr);
std::size_t encode(Version v, const CommandMessage& m, std::span<std::uint8_t> out, const char** error = nullptr);

bool decode(Version v, std::span<const std::uint8_t> datagram, MonitorMessage& out, const char** error = nullptr);
bool decode(Version v, std::span<const std::uint8_t> datagram, CommandMessage& out, const char** error = nullptr);

// The standard reflected CRC-32 (zlib's crc32), as FRI 2.7 frames use it.
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace capek::fri
