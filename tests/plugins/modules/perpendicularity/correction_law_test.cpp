// The correction law (paper Eq. 7, 8; docs/conventions.md §Correction law) against closed forms
// and in an ideal closed loop.
#include "correction_law.hpp"

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

#include <deque>
#include <random>

using namespace mint;
using perpendicularity::pivot_increment;
using perpendicularity::predicted_flange;
using perpendicularity::rotation_between;
using perpendicularity::tilt_error;
using sdk::Pose;
using sdk::Vec3;

namespace {

Pose kuka(double x, double y, double z, double a, double b, double c) {
  return sdk::pose_from_kuka({x, y, z, a, b, c});
}

// A plane in BASE through `point` with unit normal `n` (pointing away from the module).
struct Plane {
  Vec3 point, n;
  // Where a beam (origin o, direction d, BASE) meets the plane; its distance along the beam.
  double distance(const Vec3& o, const Vec3& d) const { return (point - o).dot(n) / d.dot(n); }
};

}  // namespace

TEST(CorrectionLaw, RotationBetweenClosedForms) {
  const Vec3 r = rotation_between(Vec3::UnitZ(), Vec3::UnitX());
  EXPECT_NEAR(r.y(), M_PI / 2, 1e-15);
  EXPECT_NEAR(r.x(), 0, 1e-15);
  EXPECT_NEAR(r.z(), 0, 1e-15);
  const Vec3 t = Vec3(0.1, -0.2, 1).normalized();
  const Vec3 rt = rotation_between(Vec3::UnitZ(), t);
  EXPECT_NEAR((Eigen::AngleAxisd(rt.norm(), rt.normalized()) * Vec3::UnitZ() - t).norm(), 0, 1e-15);
  EXPECT_NEAR(rt.z(), 0.0, 1e-15) << "the smallest rotation has no twist about z";
  EXPECT_EQ(rotation_between(Vec3::UnitZ(), Vec3::UnitZ()), Vec3::Zero());
  EXPECT_NEAR(rotation_between(Vec3::UnitZ(), -Vec3::UnitZ()).norm(), M_PI, 1e-15);
}

TEST(CorrectionLaw, PredictedFlangeComposesInFlightIncrementsInOrder) {
  const Pose fsoll = kuka(100, 0, 500, 10, 0, 180);
  const Pose a = kuka(1, 0, 0, 0, 0, 0.5), b = kuka(0, 2, 0, 0, 0.3, 0);
  const Pose inflight[] = {a, b};
  EXPECT_TRUE(predicted_flange(fsoll, inflight).isApprox(fsoll * a * b, 1e-14));
  EXPECT_FALSE(predicted_flange(fsoll, inflight).isApprox(fsoll * b * a, 1e-6));
  EXPECT_TRUE(predicted_flange(fsoll, {}).isApprox(fsoll, 0));
}

TEST(CorrectionLaw, PivotIncrementTurnsTheModuleAboutTheSpot) {
  const Pose P = kuka(800, -200, 900, 30, 10, 170);
  const Pose F_H_S = kuka(5, -3, 250, 0, 0, 0);
  const Vec3 pivot = (P * F_H_S) * Vec3(0, 0, 120);  // a point 120 mm in front of the module
  const Vec3 rot(sdk::deg2rad(1.0), sdk::deg2rad(-2.0), 0.0);
  const Pose dF = pivot_increment(P, F_H_S, rot, pivot);
  const Pose moved = P * dF;
  // The pivot is a fixed point of the motion.
  const Vec3 pivot_in_module_before = (P * F_H_S).inverse() * pivot;
  const Vec3 pivot_after = (moved * F_H_S) * pivot_in_module_before;
  EXPECT_LT((pivot_after - pivot).norm(), 1e-9);
  // The module turned by exactly `rot`, expressed in the (predicted) module frame.
  const sdk::Mat3 relative = (P * F_H_S).linear().transpose() * (moved * F_H_S).linear();
  const Eigen::AngleAxisd aa(relative);
  EXPECT_NEAR((aa.axis() * aa.angle() - rot).norm(), 0, 1e-12);
}

TEST(CorrectionLaw, TiltErrorOfATiltedPlaneIsItsTiltInTheModuleFrame) {
  const Pose fist = kuka(0, 0, 1000, 0, 0, 180);  // tool pointing down
  const Pose F_H_S = Pose::Identity();
  const Vec3 normal_module = (Eigen::AngleAxisd(0.02, Vec3::UnitX()) * Vec3::UnitZ());
  const auto e = tilt_error(fist, fist, F_H_S, Vec3(0, 0, 100), normal_module);
  EXPECT_NEAR(e.from_measured_rad.x(), 0.02, 1e-15);
  EXPECT_NEAR((e.from_predicted_rad - e.from_measured_rad).norm(), 0, 1e-15);
  EXPECT_NEAR((e.spot_base_mm - Vec3(0, 0, 900)).norm(), 0, 1e-12);
  // A predicted pose already turned by the error leaves nothing to do.
  const Pose predicted = fist * Pose(Eigen::AngleAxisd(0.02, Vec3::UnitX()));
  const auto e2 = tilt_error(fist, predicted, F_H_S, Vec3(0, 0, 100), normal_module);
  EXPECT_LT(e2.from_predicted_rad.norm(), 1e-15);
}

// An ideal loop: exact measurement of a fixed tilted plane, a robot with a d-cycle transport
// delay, unit gain, no limits. With every in-flight increment compensated the module is square
// after d cycles and stays there; the spot does not move.
struct IdealLoop {
  IdealLoop(int d, int compensated) : delay(d), inflight_compensated(compensated) {}
  int delay;
  int inflight_compensated;
  Pose F_H_S = kuka(0, 0, 200, 0, 0, 0);
  Plane plane{Vec3(0, 0, 0), Vec3(0, 0, -1)};
  Pose fsoll = Pose::Identity();
  std::deque<Pose> pipeline;  // increments sent, not yet applied (front = oldest)
  std::deque<Pose> history;   // what was sent, newest first
  std::vector<double> tilt_deg;
  std::vector<double> signed_tilt_y_deg;
  Vec3 first_spot = Vec3::Constant(NAN);
  double max_spot_drift_mm = 0;

  void run(int ticks) {
    for (int i = 0; i < ticks; ++i) {
      // apply increments whose delay expired (sent at i - delay)
      if (static_cast<int>(pipeline.size()) >= delay) {
        fsoll = fsoll * pipeline.front();
        pipeline.pop_front();
      }
      const Pose module = fsoll * F_H_S;
      // exact measurement: beam of S1 along module z from the module origin
      const Vec3 o = module.translation(), d = module.linear().col(2);
      const double s1 = plane.distance(o, d);
      const Vec3 spot_module(0, 0, s1);
      const Vec3 normal_module = module.linear().transpose() * plane.n;
      tilt_deg.push_back(sdk::rad2deg(std::atan2(normal_module.cross(Vec3::UnitZ()).norm(), normal_module.z())));
      std::vector<Pose> inflight;
      for (int k = std::min<int>(inflight_compensated, static_cast<int>(history.size())) - 1; k >= 0; --k)
        inflight.push_back(history[k]);
      const Pose predicted = predicted_flange(fsoll, inflight);
      const auto e = tilt_error(fsoll, predicted, F_H_S, spot_module, normal_module);
      signed_tilt_y_deg.push_back(sdk::rad2deg(e.from_measured_rad.y()));
      if (!first_spot.allFinite()) first_spot = e.spot_base_mm;
      max_spot_drift_mm = std::max(max_spot_drift_mm, (e.spot_base_mm - first_spot).norm());
      const Pose inc = pivot_increment(predicted, F_H_S, e.from_predicted_rad, e.spot_base_mm);
      pipeline.push_back(inc);
      history.push_front(inc);
    }
  }
};

TEST(CorrectionLaw, IdealLoopWithFullInFlightCompensationIsDeadbeat) {
  IdealLoop loop(2, 1);                            // d = 2: one increment in flight
  loop.fsoll = kuka(10, 20, 400, 15, 3.0, 177.0);  // tilted 3 deg / 3 deg against the plane
  loop.run(40);
  EXPECT_GT(loop.tilt_deg[0], 3.0);
  EXPECT_LT(loop.tilt_deg[2], sdk::rad2deg(1e-9));
  EXPECT_LT(loop.tilt_deg.back(), sdk::rad2deg(1e-9));
  EXPECT_LT(loop.max_spot_drift_mm, 1e-6);
}

// Linear analysis of the same loop (error x, increment u, delay d):
//   d = 2, nothing compensated:  u_k = x_k           -> z^2 - z + 1 = 0, |z| = 1: a sustained
//                                                       oscillation, 100 % overshoot.
//   d = 3, last one compensated: u_k = x_k - u_{k-1} -> z^3 - z + 1 = 0, a root at -1.3247: unstable.
//   any d, all compensated:      deadbeat after d cycles.
// So the paper's one-increment compensation is exact only when one increment is in flight.
TEST(CorrectionLaw, InFlightCompensationDecidesBetweenDeadbeatOscillationAndDivergence) {
  auto run = [](int delay, int compensated) {
    IdealLoop loop(delay, compensated);
    loop.fsoll = kuka(0, 0, 400, 0, 2.0, 180.0);  // 2 deg about one axis
    loop.run(30);
    return loop.signed_tilt_y_deg;
  };
  const auto d2_none = run(2, 0);
  const auto d2_all = run(2, 1);
  const auto d3_last = run(3, 1);
  const auto d3_all = run(3, 2);
  const double step = d2_none[0];
  ASSERT_NEAR(std::abs(step), 2.0, 1e-9);
  // d = 2, none: the error swings to -step and back (period 6), never settling.
  double worst = 0;
  for (double v : d2_none) worst = std::max(worst, -v * (step > 0 ? 1 : -1));
  EXPECT_NEAR(worst / std::abs(step), 1.0, 1e-6) << "100 % overshoot";
  double late_swing = 0;  // over the last period (6 cycles)
  for (std::size_t i = d2_none.size() - 6; i < d2_none.size(); ++i)
    late_swing = std::max(late_swing, std::abs(d2_none[i]));
  EXPECT_NEAR(late_swing, std::abs(step), 1e-6) << "still oscillating after 30 cycles";
  // d = 3, last only: grows (|root| = 1.3247).
  EXPECT_GT(std::abs(d3_last[20]), 10 * std::abs(step));
  // all compensated: square after d cycles.
  EXPECT_LT(std::abs(d2_all[2]), 1e-9);
  EXPECT_LT(std::abs(d3_all[3]), 1e-9);
  EXPECT_LT(std::abs(d3_all.back()), 1e-9);
  std::printf(
      "2 deg step: d=2 none peak overshoot %.1f %%, d=3 last-only |error| after 20 cycles %.1f deg, "
      "full compensation residual %.2g deg\n",
      100 * worst / std::abs(step), std::abs(d3_last[20]), std::abs(d3_all.back()));
}
