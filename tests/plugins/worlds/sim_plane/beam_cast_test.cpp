// Closed forms for the world's beam cast (plugins/worlds/sim_plane/beam_cast.hpp): a beam given in
// the flange frame against the plane.
#include <beam_cast.hpp>

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

#include <cmath>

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
  const sdk::Pose vertical =
      plane_at(100.0, Eigen::AngleAxisd(sdk::deg2rad(90.0), sdk::Vec3::UnitY()).toRotationMatrix());
  EXPECT_TRUE(std::isnan(sim::cast_beam_mm(sdk::Pose::Identity(), beam(5, 0), vertical)));
  EXPECT_TRUE(std::isnan(sim::cast_beam_mm(sdk::Pose::Identity(), beam(0, 0), plane_at(-100.0))));
  // The normal's sign does not matter: a plane facing the module is still hit.
  const sdk::Pose flipped =
      plane_at(100.0, Eigen::AngleAxisd(sdk::deg2rad(180.0), sdk::Vec3::UnitX()).toRotationMatrix());
  EXPECT_NEAR(sim::cast_beam_mm(sdk::Pose::Identity(), beam(0, 0), flipped), 100.0, 1e-10);
}
