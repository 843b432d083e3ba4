#pragma once
#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <limits>
#include <memory>
#include <new>
#include <stdexcept>
#include <type_traits>
#include <utility>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace capek {

// A bounded lock-free ring for exactly one producer thread and one consumer thread: the
// control loop publishes a Sample per cycle, the GUI or the recorder drains it
// (shared/docs/architecture.md). The producer never blocks and never allocates; a full ring
// is reported, not waited on, so the loop's timing does not depend on how fast the
// consumer is.
//
// Positions are free-running counters (slot = position & mask): tail - head tells full
// from empty without sacrificing a slot, and stays right across an unsigned wrap because
// the capacity divides 2^N. Each side keeps a private copy of the other's last position
// and reloads it only when that copy says full (producer) or not enough (consumer), so
// while there is room, or a backlog, a side does not touch the other's cache line.
//
// Any thread may call capacity() and size_approx(); try_push() belongs to the producer,
// try_pop() and drain() to the consumer.
template <class T>
class SpscRing {
  static_assert(std::is_default_constructible_v<T> && std::is_copy_assignable_v<T>,
                "slots are constructed once, up front, and then assigned");

 public:
  // Rounds `min_capacity` up to a power of two (at least 1). All memory is allocated and
  // initialised here, so the pages are resident before the first push.
  explicit SpscRing(std::size_t min_capacity)
      : capacity_(round_up(min_capacity)), mask_(capacity_ - 1), slots_(allocate(capacity_)) {}

  SpscRing(const SpscRing&) = delete;
  SpscRing& operator=(const SpscRing&) = delete;

  // Producer. False when the ring is full; the value is then not stored.
  bool try_push(const T& value) noexcept(std::is_nothrow_copy_assignable_v<T>) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_cache_ == capacity_) {
      // Acquire: the consumer has finished reading the slot it released before we reuse it.
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail - head_cache_ == capacity_) return false;
    }
    slots_[tail & mask_] = value;
    // Release: the consumer that sees the new tail sees the slot's contents.
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer. False when the ring is empty.
  bool try_pop(T& out) noexcept(std::is_nothrow_copy_assignable_v<T>) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head == tail_cache_) return false;
    }
    out = slots_[head & mask_];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer. Calls f(const T&) on up to `max` elements in order, in place (no copy out),
  // and returns how many it consumed. Each slot is released as soon as f returns, so the
  // producer gets room back during a long drain; an element whose f throws stays in the
  // ring. f must not use this ring's consumer side.
  template <class F>
  std::size_t drain(F&& f, std::size_t max = std::numeric_limits<std::size_t>::max()) {
    std::size_t head = head_.load(std::memory_order_relaxed);
    if (tail_cache_ - head < max) tail_cache_ = tail_.load(std::memory_order_acquire);
    const std::size_t n = std::min(tail_cache_ - head, max);
    for (std::size_t i = 0; i < n; ++i, ++head) {
      f(std::as_const(slots_[head & mask_]));
      head_.store(head + 1, std::memory_order_release);
    }
    return n;
  }

  // Elements in the ring at some moment during the call: exact from either side's own
  // thread when the other is idle, a snapshot otherwise.
  std::size_t size_approx() const noexcept {
    // Head first: the tail read after it is at least as new, so the difference is never
    // negative; it can exceed the capacity only through the race, hence the clamp.
    const std::size_t head = head_.load(std::memory_order_acquire);
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    return std::min(tail - head, capacity_);
  }

  std::size_t capacity() const noexcept { return capacity_; }

 private:
  static constexpr std::size_t kCacheLine = 64;

  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  struct SlotsDeleter {
    std::size_t count = 0;
    std::size_t bytes = 0;
    std::size_t align = 0;
    void operator()(T* p) const noexcept {
      std::destroy_n(p, count);
      ::operator delete (p, bytes, std::align_val_t{align});
    }
  };
  using Slots = std::unique_ptr<T[], SlotsDeleter>;

  static std::size_t round_up(std::size_t n) {
    // bit_ceil is undefined beyond the largest power of two; the byte count (plus the
    // huge-page rounding in allocate) must not overflow either.
    constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
    constexpr std::size_t kLargestPowerOfTwo = std::size_t{1} << (std::numeric_limits<std::size_t>::digits - 1);
    const std::size_t c = n > kLargestPowerOfTwo ? 0 : std::bit_ceil(std::max<std::size_t>(n, 1));
    if (c == 0 || c > (kMax - kHugePage) / sizeof(T)) throw std::length_error("SpscRing capacity too large");
    return c;
  }

  static Slots allocate(std::size_t count) {
    SlotsDeleter d{count, count * sizeof(T), std::max(alignof(T), kCacheLine)};
#if defined(__linux__)
    // A large ring in 2 MiB pages: prefaulting it then takes one fault per 2 MiB instead of
    // per 4 KiB (on a VM, ~20 µs each: 2.4 s instead of 0.1 s for 512 MiB), and the
    // consumer walking it misses the TLB far less. Best effort: without transparent huge
    // pages the advice is ignored.
    if (d.bytes >= kHugePage) {
      d.align = kHugePage;
      d.bytes = (d.bytes + kHugePage - 1) / kHugePage * kHugePage;
    }
#endif
    void* raw = ::operator new (d.bytes, std::align_val_t{d.align});
#if defined(__linux__)
    if (d.align == kHugePage) ::madvise(raw, d.bytes, MADV_HUGEPAGE);
#endif
    T* first = static_cast<T*>(raw);
    try {
      std::uninitialized_value_construct_n(first, count);  // touches every page
    } catch (...) {
      ::operator delete (raw, d.bytes, std::align_val_t{d.align});
      throw;
    }
    return Slots(first, d);
  }

  // Read by both sides, written never: a line of its own, so it is never invalidated.
  alignas(kCacheLine) const std::size_t capacity_;
  const std::size_t mask_;
  const Slots slots_;

  // The producer's line: its position and its copy of the consumer's.
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};
  std::size_t head_cache_ = 0;

  // The consumer's line.
  alignas(kCacheLine) std::atomic<std::size_t> head_{0};
  std::size_t tail_cache_ = 0;
  // No tail padding needed: alignas rounds sizeof up to whole lines, so whatever follows
  // this object starts on a line of its own.
};

}  // namespace capek
