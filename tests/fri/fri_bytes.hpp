#pragma once
// Hand-building protobuf bytes for the FRI tests: each helper is the wire rule it names, so an
// expected datagram in a test reads like the hand-checked encoding it is.
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <vector>

namespace capek::fri::testing {

using Bytes = std::vector<std::uint8_t>;

inline Bytes varint(std::uint64_t v) {
  Bytes b;
  do {
    std::uint8_t byte = v & 0x7f;
    v >>= 7;
    if (v) byte |= 0x80;
    b.push_back(byte);
  } while (v);
  return b;
}
inline Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}
inline Bytes tag(int field, int wire) {
  return varint(static_cast<std::uint64_t>(field << 3 | wire));
}
inline Bytes le64(double d) {
  Bytes b(8);
  std::memcpy(b.data(), &d, 8);  // x86-64 and the wire are both little-endian
  return b;
}
inline Bytes le32(std::uint32_t v) {
  return {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v >> 8), static_cast<std::uint8_t>(v >> 16),
          static_cast<std::uint8_t>(v >> 24)};
}
inline Bytes field_varint(int field, std::uint64_t v) {
  return cat({tag(field, 0), varint(v)});
}
inline Bytes field_double(int field, double v) {
  return cat({tag(field, 1), le64(v)});
}
inline Bytes field_bytes(int field, const Bytes& body) {
  return cat({tag(field, 2), varint(body.size()), body});
}
inline Bytes unpacked_doubles(int field, std::initializer_list<double> v) {
  Bytes out;
  for (double d : v) out = cat({out, field_double(field, d)});
  return out;
}
inline Bytes packed_doubles(int field, std::initializer_list<double> v) {
  Bytes body;
  for (double d : v) body = cat({body, le64(d)});
  return field_bytes(field, body);
}
inline Bytes header(std::uint32_t id, std::uint32_t seq, std::uint32_t reflected) {
  return field_bytes(1, cat({field_varint(1, id), field_varint(2, seq), field_varint(3, reflected)}));
}

}  // namespace capek::fri::testing
