// The one clipping rule (mint/sdk/step_limit.hpp, docs/architecture.md "One clipping rule"):
// closed forms of the scale factor when the rotation or the translation binds, refusal of
// garbage, the pivot of a rotation about a point, and the step-change (rate) limit.
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/step_limit.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>

namespace {

using namespace mint;
using sdk::Pose;
using sdk::StepOutcome;
using sdk::Vec3;

// A rotation by `deg` about `axis` through the point `pivot`: [R, (I - R) pivot].
Pose rotation_about(const Vec3& pivot, const Vec3& axis, double deg) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(sdk::deg2rad(deg), axis.normalized()).toRotationMatrix();
  p.translation() = (sdk::Mat3::Identity() - p.linear()) * pivot;
  return p;
}

Pose translation(const Vec3& t) {
  Pose p = Pose::Identity();
  p.translation() = t;
  return p;
}

}  // namespace

TEST(StepScale, IsOneWithinAndTheSmallerRatioBeyond) {
  const sdk::StepLimit l{0.1, 2.0};
  EXPECT_EQ(sdk::step_scale(0.05, 1.0, l), 1.0);
  EXPECT_EQ(sdk::step_scale(0.1, 2.0, l), 1.0) << "on the limit is within";
  EXPECT_DOUBLE_EQ(sdk::step_scale(0.4, 1.0, l), 0.25);   // rotation binds: 0.1 / 0.4
  EXPECT_DOUBLE_EQ(sdk::step_scale(0.05, 8.0, l), 0.25);  // translation binds: 2 / 8
  EXPECT_DOUBLE_EQ(sdk::step_scale(0.2, 10.0, l), 0.2);   // both over: min(0.5, 0.2)
}

TEST(LimitStep, RotationBoundScalesAngleAndTranslationByTheSameFactor) {
  const Vec3 spot(0, 0, 700), axis = Vec3(1, 2, 0).normalized();
  const Pose in = rotation_about(spot, axis, 0.3);
  Pose d = in;
  ASSERT_EQ(sdk::limit_step(d, {sdk::deg2rad(0.1), 100.0}), StepOutcome::scaled);
  const Eigen::AngleAxisd aa(d.linear());
  // f = 0.1 / 0.3: the angle lands on the limit, the axis is kept, t' = f t.
  EXPECT_NEAR(sdk::rad2deg(aa.angle()), 0.1, 1e-12);
  EXPECT_NEAR(aa.axis().dot(axis), 1.0, 1e-12);
  EXPECT_LT((d.translation() - in.translation() / 3.0).norm(), 1e-12);
}

TEST(LimitStep, TranslationBoundScalesTheRotationWithIt) {
  // 0.3 deg about a spot 700 mm away moves the flange by 2 * 700 * sin(0.15 deg) = 3.665 mm:
  // with a 3 mm limit f = 3 / 3.665, the translation lands on 3 mm and the angle is 0.3 deg * f.
  // (sim_kuka used to scale as a screw, by bisection, to 2 asin(3 / 1400); the one rule is this.)
  const Pose in = rotation_about(Vec3(0, 0, 700), Vec3::UnitX(), 0.3);
  const double length = 2.0 * 700.0 * std::sin(sdk::deg2rad(0.15));
  ASSERT_NEAR(in.translation().norm(), length, 1e-12);
  Pose d = in;
  ASSERT_EQ(sdk::limit_step(d, {sdk::deg2rad(0.5), 3.0}), StepOutcome::scaled);
  const double f = 3.0 / length;
  EXPECT_NEAR(d.translation().norm(), 3.0, 1e-12);
  EXPECT_NEAR(sdk::rad2deg(Eigen::AngleAxisd(d.linear()).angle()), 0.3 * f, 1e-12);
  EXPECT_NEAR(Eigen::AngleAxisd(d.linear()).axis().x(), 1.0, 1e-12);

  // A pure translation is scaled along itself.
  Pose t = translation(Vec3(0, 3, 4));
  ASSERT_EQ(sdk::limit_step(t, {0.1, 0.5}), StepOutcome::scaled);
  EXPECT_NEAR(t.translation().norm(), 0.5, 1e-15);
  EXPECT_NEAR(t.translation().y(), 0.3, 1e-15);
  EXPECT_TRUE(t.linear().isIdentity(0.0));
}

TEST(LimitStep, WithinLimitsIsLeftBitForBit) {
  Pose small = rotation_about(Vec3(10, -20, 300), Vec3(0, 1, 1), 0.05);
  small.translation() += Vec3(0.01, 0.0, 0.0);
  const Pose before = small;
  EXPECT_EQ(sdk::limit_step(small, {sdk::deg2rad(0.1), 0.5}), StepOutcome::within);
  EXPECT_TRUE(small.isApprox(before, 0.0));
  Pose zero = Pose::Identity();
  EXPECT_EQ(sdk::limit_step(zero, {0.0, 0.0}), StepOutcome::within) << "a hold is always within";
}

TEST(LimitStep, ADownstreamLimiterToleratesRoundOffOnly) {
  // 1e-12 over the limit: the core (tolerance 0) clips it; a robot behind it does not.
  const double max = sdk::deg2rad(0.5);
  Pose over = Pose::Identity();
  over.linear() = Eigen::AngleAxisd(max * (1.0 + 1e-12), Vec3::UnitY()).toRotationMatrix();
  Pose core = over, robot = over;
  EXPECT_EQ(sdk::limit_step(core, {max, 8.0}), StepOutcome::scaled);
  EXPECT_EQ(sdk::limit_step(robot, {max, 8.0, sdk::kDownstreamTolerance}), StepOutcome::within);
  EXPECT_TRUE(robot.isApprox(over, 0.0));
  // Beyond round-off both clip, onto the limit itself (not onto limit * (1 + tolerance)).
  Pose far = Pose::Identity();
  far.linear() = Eigen::AngleAxisd(max * 1.01, Vec3::UnitY()).toRotationMatrix();
  EXPECT_EQ(sdk::limit_step(far, {max, 8.0, sdk::kDownstreamTolerance}), StepOutcome::scaled);
  EXPECT_NEAR(Eigen::AngleAxisd(far.linear()).angle(), max, 1e-15);
}

TEST(LimitStep, RefusesWhatIsNotFiniteOrNotRigid) {
  const sdk::StepLimit l{1.0, 100.0};
  auto refused = [&](Pose p) {
    const StepOutcome o = sdk::limit_step(p, l);
    return o == StepOutcome::refused && p.isApprox(Pose::Identity(), 0.0);
  };
  Pose nan = rotation_about(Vec3(0, 0, 100), Vec3::UnitY(), 0.2);
  nan.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(refused(nan));
  Pose inf = Pose::Identity();
  inf.linear()(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(refused(inf));
  Pose shear = Pose::Identity();
  shear.linear()(0, 1) = 0.3;  // determinant 1, but not a rotation
  EXPECT_TRUE(refused(shear));
  Pose mirror = Pose::Identity();
  mirror.linear()(2, 2) = -1.0;  // orthonormal, determinant -1
  EXPECT_TRUE(refused(mirror));
  Pose scaled = Pose::Identity();
  scaled.linear() *= 1.001;
  EXPECT_TRUE(refused(scaled));
  EXPECT_TRUE(sdk::is_rigid(rotation_about(Vec3(1, 2, 3), Vec3(3, 2, 1), 30.0)));
  EXPECT_FALSE(sdk::is_rigid(shear));
}

TEST(LimitStep, KeepsThePivotOfARotationAboutAPointToFirstOrder) {
  // A rotation by theta about x through p = (0, 0, r), clipped by f: in the plane normal to the
  // axis, with complex numbers, p moves by r |(f - 1) - f e^{i theta} + e^{i f theta}|, which is
  // f (1 - f) theta^2 r / 2 to second order. Unclipped, p does not move at all.
  const double r = 700.0, theta = sdk::deg2rad(0.6), max = sdk::deg2rad(0.5);
  const Vec3 spot(0, 0, r);
  Pose d = rotation_about(spot, Vec3::UnitX(), 0.6);
  EXPECT_LT((d * spot - spot).norm(), 1e-12);
  ASSERT_EQ(sdk::limit_step(d, {max, 100.0}), StepOutcome::scaled);
  const double f = max / theta;
  const std::complex<double> i(0.0, 1.0);
  const double moved = r * std::abs((f - 1.0) - f * std::exp(i * theta) + std::exp(i * f * theta));
  EXPECT_NEAR((d * spot - spot).norm(), moved, 1e-12);
  EXPECT_NEAR(moved, f * (1.0 - f) * theta * theta * r / 2.0, 1e-6);
  EXPECT_LT(moved, 0.006) << "mm, for a 0.6 deg request clipped to 0.5 deg about a spot 700 mm away";
}

TEST(LimitStepChange, MovesFromThePreviousIncrementByTheAllowedChange) {
  // From rest toward 0.5 deg about x with 0.2 deg of change allowed: g = 0.4.
  Pose d = rotation_about(Vec3::Zero(), Vec3::UnitX(), 0.5);
  ASSERT_TRUE(sdk::limit_step_change(d, Pose::Identity(), {sdk::deg2rad(0.2), 100.0}));
  EXPECT_NEAR(sdk::rad2deg(sdk::rotation_vector(d.linear()).x()), 0.2, 1e-12);
  // Translation bound: from (1, 0, 0) toward (1, 4, 0) with 1 mm of change: (1, 1, 0).
  Pose t = translation(Vec3(1, 4, 0));
  ASSERT_TRUE(sdk::limit_step_change(t, translation(Vec3(1, 0, 0)), {1.0, 1.0}));
  EXPECT_LT((t.translation() - Vec3(1, 1, 0)).norm(), 1e-15);
  // Within: untouched.
  Pose same = translation(Vec3(1, 0.5, 0));
  EXPECT_FALSE(sdk::limit_step_change(same, translation(Vec3(1, 0, 0)), {1.0, 1.0}));
  EXPECT_EQ(same.translation().y(), 0.5);
}

TEST(RotationVector, RoundTrips) {
  const Vec3 w(0.01, -0.02, 0.005);
  EXPECT_LT((sdk::rotation_vector(sdk::rotation_from_vector(w)) - w).norm(), 1e-15);
  EXPECT_TRUE(sdk::rotation_from_vector(Vec3::Zero()).isIdentity(0.0));
}
