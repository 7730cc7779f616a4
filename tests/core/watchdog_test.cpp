// The watchdog on its own: trips on an armed deadline that passed, not on a disarmed or a
// freshly re-armed one, and calls on_no_return when the stage does not come back.
#include <mint/core/watchdog.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

using mint::core::Watchdog;

TEST(Watchdog, TripsOnceWhenAnArmedStageDoesNotReturn) {
  std::atomic<int> trips{0}, no_returns{0};
  std::string stage;
  Watchdog w(
      1'000'000, 50'000'000, [&](const char* s, std::int64_t) { stage = s, ++trips; },
      [&](const char*) { ++no_returns; });
  w.start();
  w.arm("perp.update", 5'000'000);
  // bounded wait for the trip (it should come after ~5 ms)
  for (int i = 0; i < 2000 && trips == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(trips.load(), 1);
  EXPECT_EQ(stage, "perp.update");
  EXPECT_TRUE(w.tripped());
  EXPECT_STREQ(w.tripped_stage(), "perp.update");
  for (int i = 0; i < 2000 && no_returns == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(no_returns.load(), 1) << "the stage never came back";
  w.stop();
  EXPECT_EQ(trips.load(), 1);
}

TEST(Watchdog, AStageThatReturnsWithinGraceIsNotAbandoned) {
  std::atomic<int> trips{0}, no_returns{0};
  Watchdog w(
      1'000'000, 2'000'000'000, [&](const char*, std::int64_t) { ++trips; }, [&](const char*) { ++no_returns; });
  w.start();
  w.arm("robot.send", 2'000'000);
  for (int i = 0; i < 2000 && trips == 0; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_EQ(trips.load(), 1);
  w.disarm();  // the stage came back
  w.stop();
  EXPECT_EQ(no_returns.load(), 0);
}

TEST(Watchdog, DisarmedOrReArmedInTimeNeverTrips) {
  std::atomic<int> trips{0};
  Watchdog w(
      1'000'000, 1'000'000, [&](const char*, std::int64_t) { ++trips; }, [](const char*) {});
  w.start();
  for (int i = 0; i < 50; ++i) {
    w.arm("tick", 1'000'000'000);  // a generous allowance, renewed
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  w.disarm();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  w.stop();
  EXPECT_EQ(trips.load(), 0);
  EXPECT_FALSE(w.tripped());
}
