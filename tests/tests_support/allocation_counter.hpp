#pragma once

// Heap allocations made by this process so far (every thread), for tests proving that a hot path
// allocates nothing: read it before and after. Counting needs tests_support/allocation_counter.cpp
// linked into the test executable; it replaces the global operator new, so link it once.
namespace capek::test {
long allocation_count();
}  // namespace capek::test
