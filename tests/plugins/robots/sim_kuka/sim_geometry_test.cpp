// Closed forms for the simulated robot's geometry (sim_kuka): increment clipping, servo approach.
// (The beam cast is the world's: beam_cast_test.cpp.)
#include <sim_geometry.hpp>

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

using namespace mint;

namespace {
// A rotation by `deg` about `axis` through the point `pivot`: [R, (I - R) pivot].
sdk::Pose rotation_about(const sdk::Vec3& pivot, const sdk::Vec3& axis, double deg) {
  sdk::Pose p = sdk::Pose::Identity();
  p.linear() = Eigen::AngleAxisd(sdk::deg2rad(deg), axis.normalized()).toRotationMatrix();
  p.translation() = (sdk::Mat3::Identity() - p.linear()) * pivot;
  return p;
}
}  // namespace

TEST(ClipIncrement, RotationLimitKeepsAxisAndPivot) {
  const sdk::Vec3 spot(0, 0, 700), axis = sdk::Vec3(1, 2, 0).normalized();
  sdk::Pose d = rotation_about(spot, axis, 0.3);
  ASSERT_TRUE(sim::clip_increment(d, sdk::deg2rad(0.1), 100.0));
  const Eigen::AngleAxisd aa(d.linear());
  EXPECT_NEAR(sdk::rad2deg(aa.angle()), 0.1, 1e-12);
  EXPECT_NEAR(aa.axis().dot(axis), 1.0, 1e-12);
  EXPECT_LT((d * spot - spot).norm(), 1e-9) << "the spot does not move";
}

TEST(ClipIncrement, TranslationLimitScalesTheWholeScrew) {
  // 0.3 deg about a spot 700 mm away moves the flange by 2 * 700 * sin(0.15 deg) = 3.67 mm:
  // with a 3 mm limit the rotation shrinks to 2 asin(3 / 1400) and the spot stays put.
  const sdk::Vec3 spot(0, 0, 700);
  sdk::Pose d = rotation_about(spot, sdk::Vec3::UnitX(), 0.3);
  ASSERT_TRUE(sim::clip_increment(d, sdk::deg2rad(0.5), 3.0));
  EXPECT_NEAR(d.translation().norm(), 3.0, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(d.linear()).angle(), 2.0 * std::asin(3.0 / 1400.0), 1e-9);
  EXPECT_LT((d * spot - spot).norm(), 1e-9);
  // A pure translation is scaled along itself.
  sdk::Pose t = sdk::Pose::Identity();
  t.translation() = sdk::Vec3(0, 3, 4);
  EXPECT_TRUE(sim::clip_increment(t, 0.1, 0.5));
  EXPECT_NEAR(t.translation().norm(), 0.5, 1e-12);
  EXPECT_NEAR(t.translation().y(), 0.3, 1e-12);
}

TEST(ClipIncrement, WithinLimitsUntouchedAndScaleOneIsIdentity) {
  sdk::Pose small = rotation_about(sdk::Vec3(10, -20, 300), sdk::Vec3(0, 1, 1), 0.05);
  small.translation() += sdk::Vec3(0.01, 0.0, 0.0);
  const sdk::Pose before = small;
  EXPECT_FALSE(sim::clip_increment(small, sdk::deg2rad(0.1), 0.5));
  EXPECT_TRUE(small.isApprox(before, 0.0));
  // A general screw (with translation along its axis) comes back from scale 1.
  EXPECT_TRUE(sim::scale_screw(before, 1.0).isApprox(before, 1e-12));
  const sdk::Pose half = sim::scale_screw(before, 0.5);
  EXPECT_TRUE((half * half).isApprox(before, 1e-9)) << "two half screws make the whole one";
}

TEST(Approach, MovesTheGivenFraction) {
  sdk::Pose a = sdk::Pose::Identity();
  sdk::Pose b = sdk::Pose::Identity();
  b.translation() = sdk::Vec3(10, 0, 0);
  b.linear() = Eigen::AngleAxisd(sdk::deg2rad(4.0), sdk::Vec3::UnitX()).toRotationMatrix();
  const sdk::Pose q = sim::approach(a, b, 0.25);
  EXPECT_NEAR(q.translation().x(), 2.5, 1e-12);
  EXPECT_NEAR(sdk::rad2deg(sdk::rotation_angle_rad(q.linear())), 1.0, 1e-10);
}
