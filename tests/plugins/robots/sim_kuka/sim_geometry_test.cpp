// Closed forms for the world's geometry: beam against plane, increment clipping, servo approach.
#include <sim_geometry.hpp>

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

using namespace mint;

namespace {

sdk::Pose plane_at(double h, const sdk::Mat3& r = sdk::Mat3::Identity()) {
  sdk::Pose p = sdk::Pose::Identity();
  p.linear() = r;
  p.translation() = sdk::Vec3(0, 0, h);
  return p;
}

sdk::Beam beam(double x, double y) {
  sdk::Beam b;
  b.origin_mm = sdk::Vec3(x, y, 0);
  b.direction = sdk::Vec3::UnitZ();
  return b;
}

}  // namespace

TEST(CastBeam, SquarePlaneGivesItsDistance) {
  EXPECT_DOUBLE_EQ(sim::cast_beam_mm(sdk::Pose::Identity(), beam(0, 0), plane_at(150.0)), 150.0);
  EXPECT_DOUBLE_EQ(sim::cast_beam_mm(sdk::Pose::Identity(), beam(100, 85), plane_at(150.0)), 150.0);
}

TEST(CastBeam, TiltedPlaneClosedForm) {
  // Plane through (0, 0, h) turned by theta about y: normal (sin, 0, cos); a beam along z from
  // (x, 0, 0) meets it at s = h - x tan(theta).
  const double h = 120.0, theta = sdk::deg2rad(5.0);
  const sdk::Pose plane = plane_at(h, Eigen::AngleAxisd(theta, sdk::Vec3::UnitY()).toRotationMatrix());
  for (double x : {-50.0, 0.0, 20.0, 100.0})
    EXPECT_NEAR(sim::cast_beam_mm(sdk::Pose::Identity(), beam(x, 0), plane), h - x * std::tan(theta), 1e-10);
  // Turned about x by phi: normal (0, -sin, cos); a beam from (0, y, 0) meets it at h + y tan(phi).
  const double phi = sdk::deg2rad(-3.0);
  const sdk::Pose px = plane_at(h, Eigen::AngleAxisd(phi, sdk::Vec3::UnitX()).toRotationMatrix());
  EXPECT_NEAR(sim::cast_beam_mm(sdk::Pose::Identity(), beam(0, 85), px), h + 85 * std::tan(phi), 1e-10);
}

TEST(CastBeam, BeamIsGivenInTheFlangeFrame) {
  // Flange at (10, 20, 30) turned 90 deg about x: its z points along -y of BASE. A plane with
  // normal -y through y = -170 is 190 mm along the beam from the flange origin, and a beam that
  // starts 15 mm along the flange's z starts 15 mm nearer.
  sdk::Pose flange = sdk::Pose::Identity();
  flange.linear() = Eigen::AngleAxisd(sdk::deg2rad(90.0), sdk::Vec3::UnitX()).toRotationMatrix();
  flange.translation() = sdk::Vec3(10, 20, 30);
  sdk::Pose plane = sdk::Pose::Identity();
  plane.linear() = flange.linear();
  plane.translation() = sdk::Vec3(0, -170, 0);
  EXPECT_NEAR(sim::cast_beam_mm(flange, beam(0, 0), plane), 190.0, 1e-10);
  sdk::Beam b = beam(0, 0);
  b.origin_mm = sdk::Vec3(0, 0, 15);
  EXPECT_NEAR(sim::cast_beam_mm(flange, b, plane), 175.0, 1e-10);
}

TEST(CastBeam, ParallelOrBehindIsNaN) {
  const sdk::Pose vertical = plane_at(100.0, Eigen::AngleAxisd(sdk::deg2rad(90.0), sdk::Vec3::UnitY()).toRotationMatrix());
  EXPECT_TRUE(std::isnan(sim::cast_beam_mm(sdk::Pose::Identity(), beam(5, 0), vertical)));
  EXPECT_TRUE(std::isnan(sim::cast_beam_mm(sdk::Pose::Identity(), beam(0, 0), plane_at(-100.0))));
  // The normal's sign does not matter: a plane facing the module is still hit.
  const sdk::Pose flipped = plane_at(100.0, Eigen::AngleAxisd(sdk::deg2rad(180.0), sdk::Vec3::UnitX()).toRotationMatrix());
  EXPECT_NEAR(sim::cast_beam_mm(sdk::Pose::Identity(), beam(0, 0), flipped), 100.0, 1e-10);
}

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
