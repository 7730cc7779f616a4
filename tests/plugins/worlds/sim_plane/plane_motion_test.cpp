// The plane's pose in BASE: R_plane = R_origin * R_pattern(t), position fixed; the per-segment
// positioning error is bounded, constant during a hold, reproducible from the seed.
#include <plane_motion.hpp>

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

using namespace mint;
using sim::PlaneMotion;
using sim::PlanePattern;

namespace {

const std::string kStepPattern =
    std::string(MINT_SOURCE_DIR) + "/tests/plugins/worlds/sim_plane/data/step_pattern.yaml";
constexpr sdk::TimeNs ms(double v) { return static_cast<sdk::TimeNs>(v * 1e6); }

sdk::Pose origin() { return sdk::pose_from_kuka({1200.0, -300.0, 650.0, 30.0, 180.0, 0.0}); }

}  // namespace

TEST(PlaneMotion, PatternTurnsThePlaneInItsOwnFrame) {
  const PlaneMotion m(origin(), PlanePattern::load(kStepPattern), 0.0, 1);
  const sdk::Pose p = m.pose_at(ms(2000));  // holding (A, B, C) = (0, 2, 0) relative
  // B is a rotation about the origin frame's y axis: the normal tilts toward the origin's x.
  const sdk::Mat3 expected = origin().linear() * Eigen::AngleAxisd(sdk::deg2rad(2.0), sdk::Vec3::UnitY());
  EXPECT_LT(sdk::rotation_angle_rad(p.linear().transpose() * expected), 1e-12);
  const sdk::Vec3 n_rel = origin().linear().transpose() * p.linear().col(2);
  EXPECT_NEAR(n_rel.x(), std::sin(sdk::deg2rad(2.0)), 1e-12);
  EXPECT_NEAR(n_rel.y(), 0.0, 1e-12);
  EXPECT_EQ(p.translation(), origin().translation());
}

TEST(PlaneMotion, WithoutPatternThePlaneStaysExactlyAtItsOrigin) {
  const PlaneMotion m(origin(), std::nullopt, sdk::deg2rad(0.05), 1);
  EXPECT_TRUE(m.pose_at(ms(12345)).isApprox(origin(), 0.0));
}

TEST(PlaneMotion, PositioningErrorIsBoundedAndHeldPerSegment) {
  const double a = sdk::deg2rad(0.05);
  const PlaneMotion m(origin(), PlanePattern::load(kStepPattern), a, 42);
  for (std::size_t i = 0; i < 3; ++i) {
    const sdk::Vec3 e = sdk::abc_rad_from_rotation(m.segment_error(i));
    for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(e[k]), a * (1 + 1e-9)) << "segment " << i;
    EXPECT_GT(sdk::rotation_angle_rad(m.segment_error(i)), 0.0);
  }
  // Constant while holding a segment.
  EXPECT_TRUE(m.pose_at(ms(1600)).isApprox(m.pose_at(ms(2400)), 1e-15));
  // The commanded (noise-free) orientation is within the error bound of the actual one.
  const sdk::Mat3 rel_actual = origin().linear().transpose() * m.pose_at(ms(2000)).linear();
  const double dev = sdk::rotation_angle_rad(rel_actual.transpose() * m.commanded_relative_at(ms(2000)));
  EXPECT_LE(dev, std::sqrt(3.0) * a + 1e-12);
}

TEST(PlaneMotion, SameSeedSamePosesOtherSeedOtherErrors) {
  const PlaneMotion a(origin(), PlanePattern::load(kStepPattern), sdk::deg2rad(0.05), 7);
  const PlaneMotion b(origin(), PlanePattern::load(kStepPattern), sdk::deg2rad(0.05), 7);
  const PlaneMotion c(origin(), PlanePattern::load(kStepPattern), sdk::deg2rad(0.05), 8);
  for (sdk::TimeNs t = 0; t < ms(3200); t += ms(12)) {
    EXPECT_EQ(a.pose_at(t).matrix(), b.pose_at(t).matrix());
  }
  EXPECT_FALSE(a.segment_error(1).isApprox(c.segment_error(1), 1e-12));
}

TEST(PlaneMotion, PoseIsAPureFunctionOfTime) {
  const PlaneMotion m(origin(), PlanePattern::load(kStepPattern), sdk::deg2rad(0.05), 5);
  const sdk::Pose late = m.pose_at(ms(2700));
  const sdk::Pose early = m.pose_at(ms(1200));
  EXPECT_EQ(m.pose_at(ms(2700)).matrix(), late.matrix());
  EXPECT_EQ(m.pose_at(ms(1200)).matrix(), early.matrix());
}
