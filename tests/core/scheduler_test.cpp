// PeriodicScheduler on a FakeClock: exact deadlines, skipping on overrun, no burst.
#include <mint/core/clock.hpp>
#include <mint/core/scheduler.hpp>

#include <gtest/gtest.h>

#include <stdexcept>

using mint::core::FakeClock;
using mint::core::MonotonicClock;
using mint::core::PeriodicScheduler;
using mint::core::TickTiming;

namespace {
constexpr mint::sdk::TimeNs kPeriod = 12'000'000;  // 12 ms
}

TEST(FakeClock, AdvancesAndJumpsOnlyForward) {
  FakeClock clock(100);
  EXPECT_EQ(clock.now_ns(), 100);
  clock.advance(50);
  EXPECT_EQ(clock.now_ns(), 150);
  clock.sleep_until(120);  // past: no change
  EXPECT_EQ(clock.now_ns(), 150);
  clock.sleep_until(1000);
  EXPECT_EQ(clock.now_ns(), 1000);
}

TEST(MonotonicClock, StartsNearZeroAndNeverGoesBack) {
  MonotonicClock clock;
  const auto a = clock.now_ns();
  EXPECT_GE(a, 0);
  const auto b = clock.now_ns();
  EXPECT_GE(b, a);
  clock.sleep_until(b + 1'000'000);          // 1 ms
  EXPECT_GE(clock.now_ns(), b + 1'000'000);  // absolute deadline reached (no upper bound asserted)
  clock.sleep_until(0);                      // long past: returns at once
}

TEST(PeriodicScheduler, ReleasesTicksOnTheGrid) {
  FakeClock clock(5'000);
  PeriodicScheduler s(clock, kPeriod);
  s.start();
  for (std::uint64_t k = 0; k < 5; ++k) {
    const TickTiming t = s.wait_next();
    EXPECT_EQ(t.tick, k);
    EXPECT_EQ(t.deadline_ns, 5'000 + static_cast<mint::sdk::TimeNs>(k) * kPeriod);
    EXPECT_EQ(t.woke_ns, t.deadline_ns);
    EXPECT_EQ(t.lateness_ns, 0);
    EXPECT_EQ(t.missed_cycles, 0u);
    clock.advance(3'000'000);  // the cycle's work, well inside the period
  }
  EXPECT_EQ(s.overruns(), 0u);
  EXPECT_EQ(s.missed_cycles(), 0u);
}

TEST(PeriodicScheduler, AnOverrunOfTwoAndAHalfPeriodsSkipsTwoAndStaysAligned) {
  FakeClock clock;
  PeriodicScheduler s(clock, kPeriod);
  s.start();
  EXPECT_EQ(s.wait_next().deadline_ns, 0);
  clock.advance(1'000'000);
  const TickTiming t1 = s.wait_next();
  EXPECT_EQ(t1.tick, 1u);
  EXPECT_EQ(t1.deadline_ns, kPeriod);
  clock.advance(kPeriod * 5 / 2);  // tick 1's cycle runs 2.5 periods: until 3.5 periods

  const TickTiming late = s.wait_next();
  EXPECT_EQ(late.missed_cycles, 2u);  // deadlines 2P and 3P passed unused
  EXPECT_EQ(late.tick, 4u);
  EXPECT_EQ(late.deadline_ns, 4 * kPeriod);  // aligned to the original grid
  EXPECT_EQ(late.woke_ns, 4 * kPeriod);
  EXPECT_EQ(late.lateness_ns, 0);
  EXPECT_EQ(s.overruns(), 1u);
  EXPECT_EQ(s.missed_cycles(), 2u);

  // No burst: the next tick waits a full period.
  const TickTiming next = s.wait_next();
  EXPECT_EQ(next.tick, 5u);
  EXPECT_EQ(next.deadline_ns, 5 * kPeriod);
  EXPECT_EQ(next.missed_cycles, 0u);
  EXPECT_EQ(s.overruns(), 1u);
}

TEST(PeriodicScheduler, ACycleEndingExactlyOnTheNextDeadlineIsNotLate) {
  FakeClock clock;
  PeriodicScheduler s(clock, kPeriod);
  s.start();
  s.wait_next();
  clock.advance(kPeriod);
  const TickTiming t = s.wait_next();
  EXPECT_EQ(t.tick, 1u);
  EXPECT_EQ(t.missed_cycles, 0u);
  clock.advance(kPeriod + 1);  // one nanosecond too long: tick 2 is lost, tick 3 runs
  const TickTiming u = s.wait_next();
  EXPECT_EQ(u.missed_cycles, 1u);
  EXPECT_EQ(u.tick, 3u);
  EXPECT_EQ(u.deadline_ns, 3 * kPeriod);
  EXPECT_EQ(s.missed_cycles(), 1u);
}

TEST(PeriodicScheduler, CountsSeveralOverruns) {
  FakeClock clock;
  PeriodicScheduler s(clock, 4'000'000);
  s.start();
  s.wait_next();             // tick 0 at 0
  clock.advance(9'000'000);  // to 9 ms: deadlines 4 and 8 passed -> tick 3 at 12
  EXPECT_EQ(s.wait_next().deadline_ns, 12'000'000);
  clock.advance(4'500'000);  // to 16.5 ms: deadline 16 passed -> tick 5 at 20
  const TickTiming t = s.wait_next();
  EXPECT_EQ(t.tick, 5u);
  EXPECT_EQ(t.missed_cycles, 1u);
  EXPECT_EQ(s.overruns(), 2u);
  EXPECT_EQ(s.missed_cycles(), 3u);
}

TEST(PeriodicScheduler, WaitWithoutStartStartsNow) {
  FakeClock clock(777);
  PeriodicScheduler s(clock, kPeriod);
  const TickTiming t = s.wait_next();
  EXPECT_EQ(t.tick, 0u);
  EXPECT_EQ(t.deadline_ns, 777);
  EXPECT_EQ(s.start_ns(), 777);
}

// start() and the first wait are never at the same nanosecond on a real clock: tick 0 is the
// start, not a missed deadline (a realtime run used to report one overrun and one missed cycle).
TEST(PeriodicScheduler, TheFirstTickAFewMicrosecondsAfterStartIsNotLate) {
  FakeClock clock(1000);
  PeriodicScheduler s(clock, kPeriod);
  s.start();
  clock.advance(3'000);  // 3 us of set-up between start() and the loop
  const TickTiming t = s.wait_next();
  EXPECT_EQ(t.tick, 0u);
  EXPECT_EQ(t.missed_cycles, 0u);
  EXPECT_EQ(t.lateness_ns, 3'000);
  EXPECT_EQ(s.overruns(), 0u);
  const TickTiming u = s.wait_next();  // tick 1 on the grid of start()
  EXPECT_EQ(u.tick, 1u);
  EXPECT_EQ(u.deadline_ns, 1000 + kPeriod);
  EXPECT_EQ(u.missed_cycles, 0u);
}

TEST(PeriodicScheduler, RefusesANonPositivePeriod) {
  FakeClock clock;
  EXPECT_THROW(PeriodicScheduler(clock, 0), std::invalid_argument);
  EXPECT_THROW(PeriodicScheduler(clock, -5), std::invalid_argument);
}

TEST(PeriodicScheduler, OnTheMonotonicClockTicksAreNeverEarly) {
  MonotonicClock clock;
  PeriodicScheduler s(clock, 1'000'000);  // 1 ms, a few ticks only
  s.start();
  std::uint64_t last = 0;
  for (int i = 0; i < 5; ++i) {
    const TickTiming t = s.wait_next();
    EXPECT_GE(t.woke_ns, t.deadline_ns);
    EXPECT_EQ(t.lateness_ns, t.woke_ns - t.deadline_ns);
    EXPECT_EQ(t.deadline_ns, s.start_ns() + static_cast<mint::sdk::TimeNs>(t.tick) * 1'000'000);
    if (i > 0) {
      EXPECT_EQ(t.tick, last + 1 + t.missed_cycles);
    }
    last = t.tick;
  }
}
