// The sensor-fault detectors and the latch, one fault at a time, with the cycle they fire in.
#include "fault_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace mint;
using perpendicularity::DetectorSettings;
using perpendicularity::FaultCode;
using perpendicularity::FaultLatch;
using perpendicularity::SensorFaultDetector;

namespace {
constexpr sdk::TimeNs kPeriod = 12'000'000;

DetectorSettings settings() {
  DetectorSettings s;
  s.range_near_mm = 20;
  s.range_far_mm = 500;
  s.stuck_cycles = 4;
  s.max_rate_mm_s = 100;  // 1.2 mm a cycle
  s.max_age_ns = 18'000'000;
  return s;
}

sdk::DistanceSample good(double mm, std::int64_t tick) { return {mm, 0.01, tick * kPeriod, sdk::Validity::valid}; }
}  // namespace

TEST(SensorFaultDetector, CleanVaryingReadingsPass) {
  SensorFaultDetector d(settings());
  for (int k = 0; k < 100; ++k)
    EXPECT_EQ(d.check(good(150.0 + 0.5 * std::sin(k), k), sdk::Result::ok, k * kPeriod), FaultCode::none) << k;
}

TEST(SensorFaultDetector, StatusFaultsAreSeenInTheirCycle) {
  SensorFaultDetector d(settings());
  const sdk::TimeNs now = 5 * kPeriod;
  EXPECT_EQ(d.check({sdk::kNaN, sdk::kNaN, now, sdk::Validity::no_signal}, sdk::Result::no_data, now),
            FaultCode::dropout);
  EXPECT_EQ(d.check({sdk::kNaN, sdk::kNaN, now, sdk::Validity::above_range}, sdk::Result::out_of_range, now),
            FaultCode::out_of_range);
  EXPECT_EQ(d.check({sdk::kNaN, sdk::kNaN, now, sdk::Validity::below_range}, sdk::Result::out_of_range, now),
            FaultCode::out_of_range);
  EXPECT_EQ(d.check({sdk::kNaN, sdk::kNaN, now, sdk::Validity::stale}, sdk::Result::no_data, now), FaultCode::stale);
  EXPECT_EQ(d.check({sdk::kNaN, sdk::kNaN, now, sdk::Validity::fault}, sdk::Result::plugin_threw, now),
            FaultCode::device);
  // a "valid" sample whose sample() call failed is not trusted
  EXPECT_EQ(d.check(good(150, 5), sdk::Result::fault, now), FaultCode::device);
}

TEST(SensorFaultDetector, ValidButNotFiniteOrOutsideTheRange) {
  SensorFaultDetector d(settings());
  const sdk::TimeNs now = 3 * kPeriod;
  EXPECT_EQ(d.check(good(sdk::kNaN, 3), sdk::Result::ok, now), FaultCode::not_finite);
  EXPECT_EQ(d.check(good(std::numeric_limits<double>::infinity(), 3), sdk::Result::ok, now), FaultCode::not_finite);
  EXPECT_EQ(d.check(good(-std::numeric_limits<double>::infinity(), 3), sdk::Result::ok, now), FaultCode::not_finite);
  EXPECT_EQ(d.check(good(19.99, 3), sdk::Result::ok, now), FaultCode::out_of_range);
  EXPECT_EQ(d.check(good(500.01, 3), sdk::Result::ok, now), FaultCode::out_of_range);
  EXPECT_EQ(d.check(good(20.0, 3), sdk::Result::ok, now), FaultCode::none);
}

TEST(SensorFaultDetector, StaleWhenOlderThanMaxAge) {
  SensorFaultDetector d(settings());
  EXPECT_EQ(d.check(good(150, 10), sdk::Result::ok, 10 * kPeriod + 18'000'000), FaultCode::none);  // exactly the limit
  EXPECT_EQ(d.check(good(150.1, 10), sdk::Result::ok, 10 * kPeriod + 18'000'001), FaultCode::stale);
}

TEST(SensorFaultDetector, StuckAfterExactlyStuckCyclesEqualReadings) {
  SensorFaultDetector d(settings());
  EXPECT_EQ(d.check(good(150.25, 0), sdk::Result::ok, 0), FaultCode::none);
  EXPECT_EQ(d.check(good(150.25, 1), sdk::Result::ok, kPeriod), FaultCode::none);       // 2 equal
  EXPECT_EQ(d.check(good(150.25, 2), sdk::Result::ok, 2 * kPeriod), FaultCode::none);   // 3 equal
  EXPECT_EQ(d.check(good(150.25, 3), sdk::Result::ok, 3 * kPeriod), FaultCode::stuck);  // 4 = stuck_cycles
  EXPECT_EQ(d.check(good(150.25, 4), sdk::Result::ok, 4 * kPeriod), FaultCode::stuck);
  EXPECT_EQ(d.check(good(150.26, 5), sdk::Result::ok, 5 * kPeriod), FaultCode::none);  // it moves again
}

TEST(SensorFaultDetector, JumpBeyondThePhysicalRate) {
  SensorFaultDetector d(settings());
  EXPECT_EQ(d.check(good(150.0, 0), sdk::Result::ok, 0), FaultCode::none);
  EXPECT_EQ(d.check(good(151.19, 1), sdk::Result::ok, kPeriod), FaultCode::none);      // 1.19 mm < 1.2
  EXPECT_EQ(d.check(good(152.40, 2), sdk::Result::ok, 2 * kPeriod), FaultCode::jump);  // 1.21 mm > 1.2
  EXPECT_EQ(d.check(good(152.41, 3), sdk::Result::ok, 3 * kPeriod), FaultCode::none);  // a step, not a drift
  EXPECT_EQ(d.check(good(140.00, 4), sdk::Result::ok, 4 * kPeriod), FaultCode::jump);  // downwards too
}

TEST(SensorFaultDetector, ChecksThatAreOffStayOff) {
  DetectorSettings s = settings();
  s.stuck_cycles = 0;
  s.max_rate_mm_s = 0;
  s.max_age_ns = 0;
  SensorFaultDetector d(s);
  for (int k = 0; k < 50; ++k)
    EXPECT_EQ(d.check(good(k % 2 ? 100.0 : 400.0, 0), sdk::Result::ok, k * kPeriod), FaultCode::none);
}

TEST(FaultLatch, HoldsUntilRecoverCyclesCleanCyclesInARow) {
  FaultLatch l(3);
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::none);
  EXPECT_EQ(l.update(FaultCode::jump), FaultCode::jump);
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::jump);    // 1 clean
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::jump);    // 2 clean
  EXPECT_EQ(l.update(FaultCode::stuck), FaultCode::stuck);  // the count starts again, newest code
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::stuck);
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::stuck);
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::none);  // 3 clean: recovered
  EXPECT_EQ(l.update(FaultCode::none), FaultCode::none);
}

TEST(FaultCode, Names) {
  EXPECT_STREQ(perpendicularity::to_string(FaultCode::stale), "stale");
  EXPECT_STREQ(perpendicularity::to_string(FaultCode::compensator), "compensator");
}
