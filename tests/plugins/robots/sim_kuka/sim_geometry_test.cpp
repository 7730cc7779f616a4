// Closed forms for the simulated robot's geometry (sim_kuka): the servo approach.
// (The beam cast is the world's: beam_cast_test.cpp.)
#include <sim_geometry.hpp>

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

using namespace mint;

namespace {

// The increment limit sim_kuka applies is the one clipping rule: tests/sdk/step_limit_test.cpp.

TEST(Approach, MovesTheGivenFraction) {
  sdk::Pose a = sdk::Pose::Identity();
  sdk::Pose b = sdk::Pose::Identity();
  b.translation() = sdk::Vec3(10, 0, 0);
  b.linear() = Eigen::AngleAxisd(sdk::deg2rad(4.0), sdk::Vec3::UnitX()).toRotationMatrix();
  const sdk::Pose q = sim::approach(a, b, 0.25);
  EXPECT_NEAR(q.translation().x(), 2.5, 1e-12);
  EXPECT_NEAR(sdk::rad2deg(sdk::rotation_angle_rad(q.linear())), 1.0, 1e-10);
}

}  // namespace
