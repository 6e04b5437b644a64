// Counts heap allocations, to prove that a hot path makes none.
//
// Include this header in exactly ONE source file of a test executable: it
// replaces the global operator new/delete for that executable.
//   const long before = crewsim::test::Allocations();
//   ...code under test...
//   EXPECT_EQ(crewsim::test::Allocations() - before, 0);
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

// GCC 12 flags the malloc/free pair as mismatched once it inlines the
// replaced operators into std::allocator; the pair is the standard way to
// replace them, so the warning is a false positive here.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

namespace crewsim::test {
inline std::atomic<long> g_allocation_count{0};
inline long Allocations() { return g_allocation_count.load(std::memory_order_relaxed); }
}  // namespace crewsim::test

void* operator new(std::size_t n) {
  crewsim::test::g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
