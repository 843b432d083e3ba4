#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

// The replaceable global operator new and delete, counting. Every non-aligned form is replaced,
// not only the two that libstdc++ forwards to: under AddressSanitizer the runtime supplies the
// forms we leave out, and its delete of our malloc'ed block would report a mismatch. The aligned
// forms stay the library's own, allocating and freeing in pairs (they are not counted).
namespace {
std::atomic<long> g_allocations{0};

void* counted(std::size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size == 0 ? 1 : size);
}
}  // namespace

void* operator new(std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  if (void* p = counted(size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

namespace capek::test {
long allocation_count() {
  return g_allocations.load(std::memory_order_relaxed);
}
}  // namespace capek::test
