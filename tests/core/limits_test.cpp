// The core's limits: whatever a module asks, the commanded stream stays within them.
#include <mint/core/limits.hpp>
#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

#include <random>

using namespace mint;
using core::CorrectionLimiter;
using core::LimitOutcome;
using sdk::Pose;
using sdk::Vec3;

namespace {
core::LimitsConfig limits() {
  core::LimitsConfig l;
  l.max_step_rotation_rad = sdk::deg2rad(0.1);
  l.max_step_translation_mm = 0.5;
  l.max_total_rotation_rad = sdk::deg2rad(5.0);
  l.max_total_translation_mm = 20.0;
  l.max_step_change_rotation_rad = sdk::deg2rad(0.2);  // inert: twice the step limit
  l.max_step_change_translation_mm = 1.0;
  return l;
}
double angle(const Pose& p) { return Eigen::AngleAxisd(p.linear()).angle(); }
}  // namespace

TEST(Limits, StepWithinIsUntouched) {
  CorrectionLimiter lim(limits());
  Pose inc = sdk::pose_from_kuka({0.1, 0, 0, 0, 0.05, 0});
  const Pose before = inc;
  EXPECT_EQ(lim.apply(inc), LimitOutcome::within);
  EXPECT_TRUE(inc.isApprox(before, 0));
}

TEST(Limits, LargeStepIsScaledKeepingDirection) {
  CorrectionLimiter lim(limits());
  Pose inc = Pose::Identity();
  inc.linear() = Eigen::AngleAxisd(sdk::deg2rad(1.0), Vec3(1, 1, 0).normalized()).toRotationMatrix();
  inc.translation() = Vec3(0.2, 0, 0);
  EXPECT_EQ(lim.apply(inc), LimitOutcome::step_scaled);
  EXPECT_NEAR(angle(inc), sdk::deg2rad(0.1), 1e-12);
  EXPECT_NEAR(inc.translation().x(), 0.02, 1e-12) << "translation scaled by the same factor (0.1)";
  const Eigen::AngleAxisd aa(inc.linear());
  EXPECT_NEAR((aa.axis() - Vec3(1, 1, 0).normalized()).norm(), 0, 1e-9);
}

TEST(Limits, NonFiniteIsRefused) {
  CorrectionLimiter lim(limits());
  Pose inc = Pose::Identity();
  inc.translation().x() = NAN;
  EXPECT_EQ(lim.apply(inc), LimitOutcome::invalid_refused);
  EXPECT_TRUE(inc.isApprox(Pose::Identity(), 0));
}

TEST(Limits, TotalRotationRefusesGoingFurtherButAllowsComingBack) {
  auto cfg = limits();
  cfg.max_total_rotation_rad = sdk::deg2rad(5.05);  // 50 steps of 0.1 deg fit, the 51st does not
  CorrectionLimiter lim(cfg);
  const Pose step(Eigen::AngleAxisd(sdk::deg2rad(0.1), Vec3::UnitX()));
  int accepted = 0;
  for (int i = 0; i < 100; ++i) {
    Pose inc = step;
    if (lim.apply(inc) == LimitOutcome::within) ++accepted;
    lim.commit(inc);
  }
  EXPECT_EQ(accepted, 50);
  EXPECT_NEAR(angle(lim.total()), sdk::deg2rad(5.0), 1e-9);
  Pose back = step.inverse();
  EXPECT_EQ(lim.apply(back), LimitOutcome::within);
}

sdk::Vec3 rotation_vector(const Pose& p) {
  const Eigen::AngleAxisd aa(p.linear());
  return aa.axis() * aa.angle();
}

core::LimitsConfig rate_limited() {
  auto l = limits();
  l.max_step_change_rotation_rad = sdk::deg2rad(0.02);
  l.max_step_change_translation_mm = 0.1;
  return l;
}

// A unit-gain module asking the full step at once: the stream ramps up by the allowed change per
// cycle, 0.02, 0.04, ... 0.1 deg, reaching the request after exactly 5 cycles.
TEST(Limits, RateLimitRampsAStepRequest) {
  CorrectionLimiter lim(rate_limited());
  const Pose request(Eigen::AngleAxisd(sdk::deg2rad(0.1), Vec3::UnitY()));
  for (int i = 1; i <= 6; ++i) {
    Pose inc = request;
    const LimitOutcome o = lim.apply(inc);
    EXPECT_EQ(o, i < 5 ? LimitOutcome::rate_limited : LimitOutcome::within) << "cycle " << i;
    EXPECT_NEAR(sdk::rad2deg(angle(inc)), 0.02 * std::min(i, 5), 1e-12) << "cycle " << i;
    EXPECT_NEAR((rotation_vector(inc).normalized() - Vec3::UnitY()).norm(), 0, 1e-12);
    lim.commit(inc);
  }
}

// Reversing a full step is a change of 0.2 deg: allowed 0.02 per cycle, so ten cycles; the
// translation has its own limit (0.1 mm per cycle) and the tighter of the two sets the pace.
TEST(Limits, RateLimitScalesTheChangeNotTheIncrement) {
  CorrectionLimiter lim(rate_limited());
  Pose forward(Eigen::AngleAxisd(sdk::deg2rad(0.1), Vec3::UnitX()));
  forward.translation() = Vec3(0, 0.3, 0);
  for (int i = 0; i < 20; ++i) {
    Pose inc = forward;
    lim.apply(inc);
    lim.commit(inc);
  }
  Pose back = forward;
  back.linear() = forward.linear().transpose();
  back.translation() = -forward.translation();
  Pose inc = back;
  EXPECT_EQ(lim.apply(inc), LimitOutcome::rate_limited);
  // rotation change asked: 0.2 deg (limit 0.02: factor 0.1); translation 0.6 mm (limit 0.1:
  // factor 1/6). One factor for both keeps the pair consistent: the tighter, 0.1.
  EXPECT_NEAR(sdk::rad2deg(rotation_vector(inc).x()), 0.1 - 0.02, 1e-12);
  EXPECT_NEAR(inc.translation().y(), 0.3 - 0.06, 1e-12);
}

// Stopping is always allowed: an exact hold (a fault, a module in its deadband) is not ramped.
TEST(Limits, HoldIsNeverRateLimited) {
  CorrectionLimiter lim(rate_limited());
  for (int i = 0; i < 10; ++i) {
    Pose inc(Eigen::AngleAxisd(sdk::deg2rad(0.1), Vec3::UnitX()));
    lim.apply(inc);
    lim.commit(inc);
  }
  Pose hold = Pose::Identity();
  EXPECT_EQ(lim.apply(hold), LimitOutcome::within);
  EXPECT_TRUE(hold.isApprox(Pose::Identity(), 0));
}

// After an increment the robot refused (send failed), the ramp restarts from rest.
TEST(Limits, NotSentRestartsTheRampFromRest) {
  CorrectionLimiter lim(rate_limited());
  const Pose request(Eigen::AngleAxisd(sdk::deg2rad(0.1), Vec3::UnitZ()));
  for (int i = 0; i < 10; ++i) {
    Pose inc = request;
    lim.apply(inc);
    lim.commit(inc);
  }
  lim.not_sent();
  Pose inc = request;
  EXPECT_EQ(lim.apply(inc), LimitOutcome::rate_limited);
  EXPECT_NEAR(sdk::rad2deg(angle(inc)), 0.02, 1e-12);
}

// Property: random module outputs (including huge and garbage ones) never make the commanded
// stream exceed the step, step-change or total limits.
TEST(Limits, RandomRequestsNeverExceedTheLimits) {
  const auto cfg = rate_limited();
  CorrectionLimiter lim(cfg);
  std::mt19937_64 rng(7);
  Pose previous = Pose::Identity();
  std::normal_distribution<double> big(0.0, 0.05), huge(0.0, 50.0);
  std::uniform_int_distribution<int> kind(0, 9);
  for (int i = 0; i < 200000; ++i) {
    Pose inc = Pose::Identity();
    const int k = kind(rng);
    const Vec3 w(big(rng), big(rng), big(rng));
    inc.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    inc.translation() = Vec3(huge(rng), huge(rng), huge(rng)) * (k < 5 ? 0.01 : 1.0);
    if (k == 9) inc.translation().y() = std::numeric_limits<double>::infinity();
    lim.apply(inc);
    ASSERT_LE(angle(inc), cfg.max_step_rotation_rad + 1e-12);
    ASSERT_LE(inc.translation().norm(), cfg.max_step_translation_mm + 1e-12);
    const bool hold = inc.isApprox(Pose::Identity(), 0);
    if (!hold) {
      ASSERT_LE((rotation_vector(inc) - rotation_vector(previous)).norm(), cfg.max_step_change_rotation_rad + 1e-12)
          << "request " << i;
      ASSERT_LE((inc.translation() - previous.translation()).norm(), cfg.max_step_change_translation_mm + 1e-12)
          << "request " << i;
    }
    lim.commit(inc);
    previous = inc;
    ASSERT_LE(angle(lim.total()), cfg.max_total_rotation_rad + 1e-9);
    ASSERT_LE(lim.total().translation().norm(), cfg.max_total_translation_mm + 1e-9);
  }
}
