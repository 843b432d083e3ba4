#include "fri/udp_socket.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace capek::fri {

std::string Endpoint::to_string() const {
  in_addr a{};
  a.s_addr = address;
  char buf[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a, buf, sizeof buf);
  return std::string(buf) + ":" + std::to_string(port);
}

bool parse_endpoint(const std::string& text, std::uint16_t default_port, Endpoint& out, Phrase* error) {
  std::string host = text;
  std::uint16_t port = default_port;
  if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    host = text.substr(0, colon);
    const std::string p = text.substr(colon + 1);
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), value);
    if (p.empty() || ec != std::errc() || end != p.data() + p.size() || value == 0 || value > 65535) {
      if (error) *error = Phrase(CAPEK_PHRASE("link", "expected HOST[:PORT] with a port in 1–65535, got '%1'"), {text});
      return false;
    }
    port = static_cast<std::uint16_t>(value);
  }
  if (host.empty()) {
    if (error) *error = Phrase(CAPEK_PHRASE("link", "expected HOST[:PORT], got '%1'"), {text});
    return false;
  }
  in_addr a{};
  if (inet_pton(AF_INET, host.c_str(), &a) != 1) {
    addrinfo hints{};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_DGRAM;
    addrinfo* res = nullptr;
    if (getaddrinfo(host.c_str(), nullptr, &hints, &res) != 0 || !res) {
      if (error) *error = Phrase(CAPEK_PHRASE("link", "cannot resolve host '%1' to an IPv4 address"), {host});
      return false;
    }
    a = reinterpret_cast<sockaddr_in*>(res->ai_addr)->sin_addr;
    freeaddrinfo(res);
  }
  out.address = a.s_addr;
  out.port = port;
  return true;
}

namespace {
sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in s{};
  s.sin_family = AF_INET;
  s.sin_addr.s_addr = e.address;
  s.sin_port = htons(e.port);
  return s;
}
}  // namespace

UdpSocket::~UdpSocket() {
  close();
}

void UdpSocket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

bool UdpSocket::open(const Endpoint& local, std::string* error) {
  Phrase why;
  const bool opened = open(local, &why);
  if (!opened && error) *error = to_string(why);
  return opened;
}

bool UdpSocket::open(const Endpoint& local, Phrase* error) {
  close();
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) {
    if (error) *error = Phrase(CAPEK_PHRASE("link", "socket: %1"), {std::strerror(errno)});
    return false;
  }
  const int on = 1;  // kernel arrival times, for latencies that include scheduling
  ::setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);
  const sockaddr_in s = to_sockaddr(local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&s), sizeof s) != 0) {
    if (error) *error = Phrase(CAPEK_PHRASE("link", "cannot bind %1: %2"), {local.to_string(), std::strerror(errno)});
    close();
    return false;
  }
  return true;
}

std::uint16_t UdpSocket::local_port() const {
  sockaddr_in s{};
  socklen_t len = sizeof s;
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&s), &len) != 0) return 0;
  return ntohs(s.sin_port);
}

namespace {
// The kernel's arrival time of the datagram msg describes (SO_TIMESTAMPNS), 0 when absent.
std::int64_t arrival_of(msghdr& msg) {
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c; c = CMSG_NXTHDR(&msg, c))
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts{};
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
    }
  return 0;
}
}  // namespace

long UdpSocket::receive(std::span<std::uint8_t> buffer, Endpoint& from, long timeout_us, std::int64_t* arrival_ns) {
  if (timeout_us != 0) {
    pollfd p{fd_, POLLIN, 0};
    // ppoll, not poll: a 1 ms period needs deadlines finer than poll's millisecond.
    timespec ts{timeout_us / 1000000, (timeout_us % 1000000) * 1000};
    const int r = ::ppoll(&p, 1, timeout_us < 0 ? nullptr : &ts, nullptr);
    if (r == 0) return 0;
    if (r < 0) return errno == EINTR ? 0 : -1;
  }
  sockaddr_in s{};
  iovec iov{buffer.data(), buffer.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_name = &s;
  msg.msg_namelen = sizeof s;
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  // Never blocks: with a zero timeout this is the poll itself (a busy-polling caller).
  const ssize_t n = ::recvmsg(fd_, &msg, MSG_TRUNC | MSG_DONTWAIT);
  if (n < 0) return (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK || errno == ECONNREFUSED) ? 0 : -1;
  if (arrival_ns) *arrival_ns = arrival_of(msg);
  from.address = s.sin_addr.s_addr;
  from.port = ntohs(s.sin_port);
  return static_cast<long>(n);
}

int UdpSocket::wait(long timeout_us) {
  pollfd p{fd_, POLLIN, 0};
  timespec ts{timeout_us / 1000000, (timeout_us % 1000000) * 1000};
  const int r = ::ppoll(&p, 1, timeout_us < 0 ? nullptr : &ts, nullptr);
  if (r < 0) return errno == EINTR ? 0 : -1;
  if (r > 0 && (p.revents & POLLNVAL)) return -1;
  return r > 0 ? 1 : 0;  // an error queued (ECONNREFUSED) is receive()'s to clear: it returns 0 for it
}

bool UdpSocket::peek(std::int64_t* arrival_ns) {
  std::uint8_t byte = 0;
  iovec iov{&byte, 1};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  if (::recvmsg(fd_, &msg, MSG_PEEK | MSG_TRUNC | MSG_DONTWAIT) < 0) return false;
  if (arrival_ns) *arrival_ns = arrival_of(msg);
  return true;
}

bool UdpSocket::send(std::span<const std::uint8_t> bytes, const Endpoint& to) {
  const sockaddr_in s = to_sockaddr(to);
  return ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&s), sizeof s) ==
         static_cast<ssize_t>(bytes.size());
}

}  // namespace capek::fri
