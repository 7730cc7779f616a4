// mint_plane_math directly: spots, the theta convention, Eq. 4 frames, the least-squares plane,
// the rotation-step helpers. Expected values are closed forms written out here.
#include <mint/plane_math/beams.hpp>
#include <mint/plane_math/estimate.hpp>
#include <mint/plane_math/plane_fit.hpp>
#include <mint/plane_math/plane_frame.hpp>
#include <mint/plane_math/rotation_step.hpp>
#include <mint/plane_math/spots.hpp>
#include <mint/plane_math/tilt.hpp>
#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace pm = mint::plane_math;
using mint::sdk::Beam;
using mint::sdk::Mat3;
using mint::sdk::Result;
using mint::sdk::Vec3;

TEST(Tilt, NormalOfTheConventionIsRyTimesRxTimesEz) {
  const double rx = 0.3, ry = -0.2;
  const Mat3 R = pm::rotation_from_tilt({rx, ry});
  // Ry(ry) * Rx(rx) * ez written out by hand.
  const Vec3 expected(std::sin(ry) * std::cos(rx), -std::sin(rx), std::cos(ry) * std::cos(rx));
  EXPECT_NEAR((R.col(2) - expected).norm(), 0.0, 1e-15);
  // and it is KUKA ABC with A = 0, B = ry, C = rx
  EXPECT_NEAR((R - mint::sdk::rotation_from_abc_rad(0.0, ry, rx)).norm(), 0.0, 1e-15);
}

TEST(Tilt, RoundTripOverTheHemisphere) {
  for (double rx = -1.4; rx <= 1.4; rx += 0.1)
    for (double ry = -1.4; ry <= 1.4; ry += 0.1) {
      const pm::Tilt t = pm::tilt_from_normal(pm::rotation_from_tilt({rx, ry}).col(2));
      EXPECT_NEAR(t.rx_rad, rx, 1e-12);
      EXPECT_NEAR(t.ry_rad, ry, 1e-12);
    }
}

TEST(Tilt, SingleAxisSignsMatchMethodMd) {
  // Plane z = s1 + g*y (tilt about x): normal (0, -g, 1)/|.|, theta_rx = +atan(g).
  const double g = 0.07;
  const pm::Tilt tx = pm::tilt_from_normal(Vec3(0, -g, 1).normalized());
  EXPECT_NEAR(tx.rx_rad, std::atan(g), 1e-15);
  EXPECT_NEAR(tx.ry_rad, 0.0, 1e-15);
  // Plane z = s1 + g*x (tilt about y): normal (-g, 0, 1)/|.|, theta_ry = -atan(g).
  const pm::Tilt ty = pm::tilt_from_normal(Vec3(-g, 0, 1).normalized());
  EXPECT_NEAR(ty.rx_rad, 0.0, 1e-15);
  EXPECT_NEAR(ty.ry_rad, -std::atan(g), 1e-15);
}

TEST(Spots, AlongEachBeam) {
  const std::array<Beam, 2> beams{Beam{{1, 2, 3}, {0, 0, 1}}, Beam{{0, 0, 0}, Vec3(1, 1, 0).normalized()}};
  const std::array<double, 2> d{10.0, std::sqrt(2.0)};
  std::array<Vec3, 2> p;
  ASSERT_EQ(pm::spots_from_distances(beams, d, p), Result::ok);
  EXPECT_NEAR((p[0] - Vec3(1, 2, 13)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((p[1] - Vec3(1, 1, 0)).norm(), 0.0, 1e-15);
}

TEST(Spots, NanIsMissingInfinityIsDegenerateSizeMismatchIsInvalid) {
  const std::array<Beam, 2> beams{};
  std::array<Vec3, 2> p;
  EXPECT_EQ(pm::spots_from_distances(beams, std::array<double, 2>{1.0, NAN}, p), Result::invalid_input);
  EXPECT_EQ(pm::spots_from_distances(beams, std::array<double, 2>{1.0, INFINITY}, p), Result::degenerate);
  EXPECT_EQ(pm::spots_from_distances(beams, std::array<double, 1>{1.0}, p), Result::invalid_input);
}

TEST(Beams, WellFormedNamesTheBadBeam) {
  std::vector<Beam> beams(3);
  std::string why;
  EXPECT_TRUE(pm::beams_well_formed(beams, 3, &why));
  beams[2].direction = Vec3(0, 0, 2);
  EXPECT_FALSE(pm::beams_well_formed(beams, 3, &why));
  EXPECT_NE(why.find("S3"), std::string::npos) << why;
  EXPECT_NE(why.find("unit"), std::string::npos) << why;
  beams[2].direction = Vec3(0, 0, 1);
  beams[1].origin_mm.x() = NAN;
  EXPECT_FALSE(pm::beams_well_formed(beams, 3, &why));
  EXPECT_NE(why.find("S2"), std::string::npos) << why;
  EXPECT_FALSE(pm::beams_well_formed(std::vector<Beam>(2), 3, &why));
  EXPECT_FALSE(pm::beams_well_formed(std::vector<Beam>(mint::sdk::kMaxSensors + 1), 3, &why));
}

TEST(Beams, CoplanarLayoutsAreDetected) {
  const Vec3 z = Vec3::UnitZ();
  // parallel beams with collinear origins
  EXPECT_TRUE(pm::beams_coplanar(std::vector<Beam>{{{0, 0, 0}, z}, {{10, 0, 0}, z}, {{25, 0, 0}, z}}));
  // three beams from one point fanned out in one plane
  EXPECT_TRUE(pm::beams_coplanar(std::vector<Beam>{
      {{0, 0, 0}, z}, {{0, 0, 0}, Vec3(1, 0, 1).normalized()}, {{0, 0, 0}, Vec3(-1, 0, 2).normalized()}}));
  // the paper's orthogonal layout, and a cone of beams from one point, are not
  EXPECT_FALSE(pm::beams_coplanar(std::vector<Beam>{{{0, 0, 0}, z}, {{100, 0, 0}, z}, {{0, 85, 0}, z}}));
  EXPECT_FALSE(pm::beams_coplanar(std::vector<Beam>{{{0, 0, 0}, Vec3(0.1, 0, 1).normalized()},
                                                    {{0, 0, 0}, Vec3(-0.1, 0.1, 1).normalized()},
                                                    {{0, 0, 0}, Vec3(-0.1, -0.1, 1).normalized()}}));
}

TEST(TriangleCondition, ClosedForms) {
  const double s = 20.0;
  // equilateral: 1
  EXPECT_NEAR(pm::triangle_condition({0, 0, 0}, {s, 0, 0}, {s / 2, s * std::sqrt(3.0) / 2, 0}), 1.0, 1e-12);
  // right isosceles (square module): sum of squares 4 s^2, area s^2/2 -> 2/sqrt(3)
  EXPECT_NEAR(pm::triangle_condition({0, 0, 0}, {s, 0, 0}, {0, s, 0}), 2.0 / std::sqrt(3.0), 1e-12);
  // collinear: infinite
  EXPECT_TRUE(std::isinf(pm::triangle_condition({0, 0, 0}, {1, 0, 0}, {2, 0, 0})));
}

TEST(PlaneFrame, Eq4OnThePaperLayoutEqualsSWhenSquare) {
  pm::PlaneFrame f;
  ASSERT_TRUE(pm::frame_from_three_points({0, 0, 50}, {100, 0, 50}, {0, 85, 50}, Vec3::UnitZ(), f));
  EXPECT_FALSE(f.flipped);
  EXPECT_NEAR((f.R - Mat3::Identity()).norm(), 0.0, 1e-15);
}

TEST(PlaneFrame, CrossProductPointingBackIsFlippedAndStaysRightHanded) {
  // S2 on +y, S3 on +x: AB x AC = -z, toward the module.
  pm::PlaneFrame f;
  ASSERT_TRUE(pm::frame_from_three_points({0, 0, 50}, {0, 85, 50}, {100, 0, 50}, Vec3::UnitZ(), f));
  EXPECT_TRUE(f.flipped);
  EXPECT_NEAR((f.R.col(2) - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.R.col(0) - Vec3::UnitY()).norm(), 0.0, 1e-15);  // x stays along AB
  EXPECT_NEAR(f.R.determinant(), 1.0, 1e-15);
}

TEST(PlaneFrame, CollinearOrCoincidentSpotsHaveNoFrame) {
  pm::PlaneFrame f;
  EXPECT_FALSE(pm::frame_from_three_points({0, 0, 0}, {1, 0, 0}, {3, 0, 0}, Vec3::UnitZ(), f));
  EXPECT_FALSE(pm::frame_from_three_points({0, 0, 0}, {0, 0, 0}, {3, 1, 0}, Vec3::UnitZ(), f));
  EXPECT_FALSE(pm::frame_from_three_points({0, 0, 0}, {1, 0, 0}, {NAN, 1, 0}, Vec3::UnitZ(), f));
}

TEST(PlaneFit, RecoversAKnownPlaneAndItsResidual) {
  // Points on z = 2 + 0.1 x - 0.05 y, then +-h alternately along the normal: RMS residual h.
  const Vec3 n = Vec3(-0.1, 0.05, 1).normalized();
  const double h = 0.01;
  std::vector<Vec3> pts;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const double x = 10.0 * i, y = 7.0 * j;
      pts.push_back(Vec3(x, y, 2 + 0.1 * x - 0.05 * y) + ((i + j) % 2 ? h : -h) * n);
    }
  pm::PlaneFitResult fit;
  ASSERT_TRUE(pm::fit_plane(pts, fit));
  EXPECT_NEAR(std::abs(fit.normal.dot(n)), 1.0, 1e-12);
  EXPECT_NEAR(fit.rms_residual_mm, h, 1e-9);
  EXPECT_GT(fit.spread_ratio, 0.5);
}

TEST(PlaneFit, CollinearPointsHaveNoSpreadAndTooFewFail) {
  pm::PlaneFitResult fit;
  ASSERT_TRUE(pm::fit_plane(std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {5, 5, 5}}, fit));
  EXPECT_LT(fit.spread_ratio, 1e-7);
  EXPECT_FALSE(pm::fit_plane(std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}}, fit));
  EXPECT_FALSE(pm::fit_plane(std::vector<Vec3>{{0, 0, 0}, {1, 1, 1}, {NAN, 0, 0}}, fit));
}

TEST(PlaneFrame, FromNormalTakesXAlongAbProjected) {
  const Vec3 n = Vec3(0, 0, 1);
  pm::PlaneFrame f;
  ASSERT_TRUE(pm::frame_from_normal(n, {0, 0, 0}, {3, 4, 7}, f));
  EXPECT_NEAR((f.R.col(0) - Vec3(0.6, 0.8, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((f.R.col(1) - Vec3(-0.8, 0.6, 0)).norm(), 0.0, 1e-15);
  EXPECT_FALSE(pm::frame_from_normal(n, {0, 0, 0}, {0, 0, 7}, f));
}

TEST(Estimate, WriteInvalidLeavesNothingUsable) {
  mint::sdk::PlaneEstimate e;
  pm::write_estimate({1, 2, 3}, pm::rotation_from_tilt({0.1, 0.2}), 1.5, e);
  EXPECT_TRUE(e.valid);
  EXPECT_NEAR(e.theta_rx_rad, 0.1, 1e-15);
  EXPECT_NEAR(e.theta_ry_rad, 0.2, 1e-15);
  pm::write_invalid(e);
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(std::isnan(e.theta_rx_rad));
  EXPECT_TRUE(std::isnan(e.theta_ry_rad));
}

TEST(Estimate, GrazingBeamsAreRefused) {
  const std::vector<Beam> beams{{{0, 0, 0}, Vec3::UnitZ()}};
  const double cos80 = std::cos(80.0 * M_PI / 180.0);
  EXPECT_TRUE(pm::beams_meet_plane(beams, pm::rotation_from_tilt({0, 79.9 * M_PI / 180}).col(2), cos80));
  EXPECT_FALSE(pm::beams_meet_plane(beams, pm::rotation_from_tilt({0, 80.1 * M_PI / 180}).col(2), cos80));
}

TEST(RotationStep, SaturationKeepsDirectionAndExactNorm) {
  const Vec3 v(3, 4, 0);
  EXPECT_NEAR((pm::saturate_norm(v, 1.0) - Vec3(0.6, 0.8, 0)).norm(), 0.0, 1e-15);
  EXPECT_EQ(pm::saturate_norm(v, 10.0), v);
  EXPECT_EQ(pm::saturate_norm(v, 0.0), Vec3::Zero());
  EXPECT_EQ(pm::effective_step_limit(0.2, 0.0), 0.2);
  EXPECT_EQ(pm::effective_step_limit(0.2, 0.1), 0.1);
  EXPECT_EQ(pm::effective_step_limit(0.2, 0.3), 0.2);
}

TEST(RotationStep, DeadbandPerAxis) {
  Vec3 u(1, 2, 3);
  pm::apply_deadband_xy(Vec3(0.4, 1.6, 9), 0.5, 1.5, u);
  EXPECT_EQ(u, Vec3(0, 2, 3));
  u = Vec3(1, 2, 3);
  pm::apply_deadband_xy(Vec3(-0.6, -1.5, 0), 0.5, 1.5, u);
  EXPECT_EQ(u, Vec3(1, 0, 3));
  u = Vec3(1, 2, 3);
  pm::apply_deadband_xy(Vec3(0, 0, 0), 0.0, 0.0, u);  // no zone
  EXPECT_EQ(u, Vec3(1, 2, 3));
}

TEST(RotationStep, ParamsAreReadWithUnitsAndChecked) {
  using mint::sdk::Params;
  EXPECT_NEAR(pm::read_max_step_rad(Params::parse("{max_step_deg: 0.1}")), 0.1 * M_PI / 180, 1e-15);
  EXPECT_THROW(pm::read_max_step_rad(Params::parse("{}")), mint::sdk::ConfigError);
  EXPECT_THROW(pm::read_max_step_rad(Params::parse("{max_step_deg: 0}")), mint::sdk::ConfigError);
  const auto db = pm::read_deadband_rad(Params::parse("{deadband_deg: [0.5, 1.5]}"));
  EXPECT_NEAR(db[0], 0.5 * M_PI / 180, 1e-15);
  EXPECT_NEAR(db[1], 1.5 * M_PI / 180, 1e-15);
  EXPECT_THROW(pm::read_deadband_rad(Params::parse("{deadband_deg: [0.5]}")), mint::sdk::ConfigError);
  EXPECT_THROW(pm::read_deadband_rad(Params::parse("{deadband_deg: [-1, 1]}")), mint::sdk::ConfigError);
}
