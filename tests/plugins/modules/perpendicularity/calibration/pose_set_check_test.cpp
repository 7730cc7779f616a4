// The pose-set checks and the fit's refusals, each with its advice.
#include "dfp_layout.hpp"

#include <mint/calibration/pose_fit.hpp>
#include <mint/calibration/pose_set_check.hpp>

#include <gtest/gtest.h>

using namespace mint;
using namespace mint::calibration;
using namespace mint::calibration::testing;

namespace {

PoseSetReport check(const SimulatedPlateData& d) {
  return check_pose_set(dfp_names(), d.readings, dfp_mount().linear(), PoseSetLimits{});
}

std::string all(const PoseSetReport& r) {
  std::string s;
  for (const auto& p : r.problems) s += p + "\n";
  return s;
}

}  // namespace

TEST(PoseSetCheck, TheRecommendedGridPasses) {
  auto sim = dfp_simulation(dfp_flange_beams());
  const auto r = check(simulate_plate_readings(sim));
  EXPECT_TRUE(r.ok()) << all(r);
  EXPECT_EQ(r.orientations, 25u);
  // A 5-step grid of +-15 deg: values -15, -7.5, 0, 7.5, 15 have a 1-sigma spread of
  // sqrt(112.5) deg about each axis (to first order: the tilts compose as rotations).
  EXPECT_NEAR(r.tilt_spread_major_deg, std::sqrt(112.5), 0.25);
  EXPECT_NEAR(r.tilt_spread_minor_deg, std::sqrt(112.5), 0.25);
}

TEST(PoseSetCheck, OneStandOffIsRefusedWithAdvice) {
  auto sim = dfp_simulation(dfp_flange_beams());
  sim.standoff_offsets_mm = {0};
  const auto r = check(simulate_plate_readings(sim));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all(r).find("several stand-off distances"), std::string::npos) << all(r);
}

TEST(PoseSetCheck, TiltsAboutOneAxisAreRefusedNamingTheMissingAxis) {
  auto sim = dfp_simulation(dfp_flange_beams());
  sim.tilt_steps = 5;
  // Only tilts about the module's x: make the y grid a single value by a zero-width grid on a
  // second simulation and keep x.
  SimulatedPlateData d;
  for (double dz : {-15.0, 0.0, 15.0})
    for (double ax : {-10.0, -5.0, 0.0, 5.0, 10.0}) {
      auto one = sim;
      one.standoff_offsets_mm = {dz};
      one.tilt_steps = 1;
      one.slide_steps = 0;
      one.home_base_T_flange = sim.home_base_T_flange * sdk::pose_from_kuka({0, 0, 0, 0, 0, ax});
      const auto part = simulate_plate_readings(one);
      d.readings.insert(d.readings.end(), part.readings.begin(), part.readings.end());
    }
  const auto r = check(d);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(all(r).find("all about one axis"), std::string::npos) << all(r);
  EXPECT_NEAR(std::abs(r.minor_axis_module.y()), 1.0, 1e-6);  // add tilts about y
}

TEST(PoseSetCheck, TooFewOrientationsAndReadings) {
  auto sim = dfp_simulation(dfp_flange_beams());
  sim.tilt_steps = 1;
  sim.slide_steps = 0;
  sim.standoff_offsets_mm = {0, 10};
  const auto d = simulate_plate_readings(sim);
  const auto r = check(d);
  EXPECT_NE(all(r).find("1 distinct orientation"), std::string::npos) << all(r);
  EXPECT_NE(all(r).find("has 2 readings"), std::string::npos) << all(r);
  // And the fit refuses on its own: 6 readings for 15 unknowns.
  EXPECT_THROW(fit_sensor_poses(dfp_names(), dfp_flange_beams(), d.readings, {}), PoseSetError);
}

TEST(PoseFitRefusal, ASingleStandOffLeavesDirectionAndOriginApartUnknownOrPoorlyKnown) {
  // Without a spread of distances the fit cannot separate a turn of a beam from a shift of its
  // origin: either the rank check refuses or the predicted uncertainty is far larger than with
  // three stand-offs.
  auto sim = dfp_simulation(dfp_truth(3));
  sim.noise_std_mm = 0.005;
  sim.repeats = 4;
  auto spread = sim;
  sim.standoff_offsets_mm = {0};
  PoseFitOptions o;
  o.noise_std_mm = 0.005;
  const auto good = fit_sensor_poses(dfp_names(), dfp_flange_beams(), simulate_plate_readings(spread).readings, o);
  try {
    const auto poor = fit_sensor_poses(dfp_names(), dfp_flange_beams(), simulate_plate_readings(sim).readings, o);
    EXPECT_GT(poor.sensors[1].direction_std_deg, 5.0 * good.sensors[1].direction_std_deg);
  } catch (const PoseSetError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot tell apart"), std::string::npos) << e.what();
  }
}

TEST(PoseFitRefusal, NoTiltIsRankDeficientAndNamesTheBeams) {
  auto sim = dfp_simulation(dfp_flange_beams());
  sim.tilt_steps = 1;
  sim.standoff_offsets_mm = {-20, -10, 0, 10, 20};
  sim.repeats = 10;
  const auto d = simulate_plate_readings(sim);
  try {
    fit_sensor_poses(dfp_names(), dfp_flange_beams(), d.readings, {});
    FAIL() << "a pure translation set cannot determine the beams";
  } catch (const PoseSetError& e) {
    EXPECT_NE(std::string(e.what()).find("do not determine all unknowns"), std::string::npos) << e.what();
  }
}
