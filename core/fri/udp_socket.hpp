#pragma once
// A bound IPv4 UDP socket: what FriLink and capek-sim need and nothing more. Not copyable;
// closes on destruction. Errors come back as text, never as exceptions.
#include <netinet/in.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "util/phrase.hpp"

namespace capek::fri {

struct Endpoint {
  std::uint32_t address = 0;  // network byte order
  std::uint16_t port = 0;     // host byte order
  bool operator==(const Endpoint&) const = default;
  std::string to_string() const;  // "127.0.0.1:30200"
};

// "HOST" or "HOST:PORT" (dotted IPv4 or a name resolving to IPv4); the port is `default_port`
// when absent. False with the reason in `error` otherwise.
bool parse_endpoint(const std::string& text, std::uint16_t default_port, Endpoint& out, Phrase* error);

class UdpSocket {
 public:
  UdpSocket() = default;
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Binds `local` (address 0 = any interface, port 0 = an ephemeral one). The reason as a phrase
  // (the system's own error text verbatim inside it) for the console, or in English.
  bool open(const Endpoint& local, Phrase* error);
  bool open(const Endpoint& local, std::string* error);
  void close();
  bool is_open() const { return fd_ >= 0; }
  std::uint16_t local_port() const;

  // Waits up to timeout_us (< 0: forever) for one datagram. Returns its size, 0 on timeout,
  // −1 on error. A datagram larger than `buffer` is reported with its true size (truncated).
  // `arrival_ns`, when given, is the kernel's arrival time of the datagram (CLOCK_REALTIME, ns),
  // so a latency measured from it includes the wait for this thread to be scheduled.
  long receive(std::span<std::uint8_t> buffer, Endpoint& from, long timeout_us, std::int64_t* arrival_ns = nullptr);
  // Waits up to timeout_us (0: only looks; < 0: forever) until a datagram is waiting, without
  // taking it: 1 when one is, 0 on timeout, −1 on error.
  int wait(long timeout_us);
  bool send(std::span<const std::uint8_t> bytes, const Endpoint& to);
  // Whether a datagram is waiting, without taking it or waiting; `arrival_ns` as receive()'s.
  bool peek(std::int64_t* arrival_ns);

 private:
  int fd_ = -1;
};

}  // namespace capek::fri
