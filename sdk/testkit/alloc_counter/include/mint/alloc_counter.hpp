#pragma once
// Counts heap allocations made by the calling thread, to prove that cycle code does not
// allocate. Link the static library `mint::alloc_counter` (CMake): it replaces the global operator
// new/delete (every variant: plain, array, sized, aligned, nothrow) with malloc/free-based ones
// that count while the calling thread has counting switched on.
//
//   mint::testing::AllocCounter::start();
//   ring.try_push(row);
//   mint::testing::AllocCounter::stop();
//   EXPECT_EQ(mint::testing::AllocCounter::count(), 0u);
#include <cstdint>

namespace mint::testing {

class AllocCounter {
 public:
  static void start() noexcept;                   // resets this thread's counts and starts counting
  static void stop() noexcept;                    // stops counting (the counts stay)
  static std::uint64_t count() noexcept;          // allocations by this thread between start and stop
  static std::uint64_t deallocations() noexcept;  // frees by this thread between start and stop
  static bool active() noexcept;
};

// Counts for the lifetime of the object; count() reads the allocations so far.
class AllocScope {
 public:
  AllocScope() noexcept { AllocCounter::start(); }
  ~AllocScope() { AllocCounter::stop(); }
  AllocScope(const AllocScope&) = delete;
  AllocScope& operator=(const AllocScope&) = delete;
  std::uint64_t count() const noexcept { return AllocCounter::count(); }
};

}  // namespace mint::testing
