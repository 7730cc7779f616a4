// The plate-based beam calibration against simulated data with a known truth.
#include "dfp_layout.hpp"

#include <mint/calibration/pose_fit.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace mint;
using namespace mint::calibration;
using namespace mint::calibration::testing;

namespace {

struct Errors {
  double origin_mm = 0;      // largest |fitted − true| origin over the sensors
  double direction_deg = 0;  // largest angle between fitted and true beam
};

Errors errors_of(const PoseFit& fit, const std::vector<sdk::Beam>& truth) {
  Errors e;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const auto& b = fit.sensors[i].fitted;
    e.origin_mm = std::max(e.origin_mm, (b.origin_mm - truth[i].origin_mm).norm());
    e.direction_deg =
        std::max(e.direction_deg, sdk::rad2deg(std::acos(std::clamp(b.direction.dot(truth[i].direction), -1.0, 1.0))));
  }
  return e;
}

PoseFit fit(const SimulatedPlateData& data, double noise = 0) {
  PoseFitOptions o;
  o.noise_std_mm = noise;
  o.flange_R_module = dfp_mount().linear();
  return fit_sensor_poses(dfp_names(), dfp_flange_beams(), data.readings, o);
}

}  // namespace

TEST(PoseFit, ModelReadingIsTheDistanceAlongTheBeamToThePlate) {
  // Plate z = 100 in BASE, flange at the origin turned 30 deg about x: the beam along flange z
  // from (0, 0, 10) meets the plate after (100 − 10·cos30)/cos30 mm.
  const sdk::Pose T = sdk::pose_from_kuka({0, 0, 0, 0, 0, 30});
  const Plate plate{sdk::Vec3::UnitZ(), 100.0};
  const double c = std::cos(sdk::deg2rad(30));
  EXPECT_NEAR(model_reading_mm({{0, 0, 10}, sdk::Vec3::UnitZ()}, T, plate), (100 - 10 * c) / c, 1e-12);
  EXPECT_TRUE(std::isnan(model_reading_mm({{0, 0, 0}, -sdk::Vec3::UnitZ()}, T, plate)));
}

TEST(PoseFit, NoiseFreeDataGiveTheTruthBack) {
  const auto truth = dfp_truth(7);
  auto sim = dfp_simulation(truth);
  sim.tilt_steps = 3;
  sim.slide_steps = 2;
  const auto data = simulate_plate_readings(sim);
  const PoseFit f = fit(data);
  ASSERT_TRUE(f.converged);
  const Errors e = errors_of(f, truth);
  EXPECT_LT(e.origin_mm, 1e-6);
  EXPECT_LT(e.direction_deg, 1e-6);
  EXPECT_LT(f.residual_rms_mm, 1e-8);
  EXPECT_NEAR(f.plate.normal.dot(data.plate.normal), 1.0, 1e-12);
  EXPECT_NEAR(f.plate.offset_mm, data.plate.offset_mm, 1e-6);
  // The nominal start was 0.3 mm / 0.5 deg off: the fit reports how far it moved.
  for (const auto& s : f.sensors) EXPECT_NEAR(s.direction_change_deg, 0.5, 1e-6);
  EXPECT_NEAR(f.sensors[1].lateral_change_mm, 0.3, 1e-4);
  EXPECT_NEAR(std::abs(f.sensors[1].zero_change_mm), 0.05, 1e-4);
  EXPECT_TRUE(f.sensors[0].zero_fixed);
  EXPECT_FALSE(f.sensors[1].zero_fixed);
}

// The brief's target: 0.01 mm and 0.01 deg with the DFP's Wenglor noise (5 um, 1 sigma).
// 5 x 5 tilts of +-15 deg about x and y at 3 stand-offs (60, 80, 100 mm), and a 3 x 3 grid of
// slides of +-50 mm across the plate: 84 poses, 20 readings per sensor at each (the sensor reads
// at kHz: 20 readings cost the robot nothing), 1680 readings per sensor.
TEST(PoseFit, WenglorNoiseRecoversPosesWithinTenMicrometresAndAHundredthDegree) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const auto truth = dfp_truth(seed);
    auto sim = dfp_simulation(truth);
    sim.noise_std_mm = 0.005;
    sim.repeats = 20;
    sim.seed = 100 + seed;
    const auto data = simulate_plate_readings(sim);
    ASSERT_EQ(data.poses, 84u);
    ASSERT_EQ(data.readings.size(), 84u * 20u * 3u);
    const PoseFit f = fit(data, 0.005);
    const Errors e = errors_of(f, truth);
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ": origin " << e.origin_mm << " mm, direction "
                                      << e.direction_deg << " deg");
    EXPECT_LT(e.origin_mm, 0.01);
    EXPECT_LT(e.direction_deg, 0.01);
    // The residual is the reading noise, and the predicted uncertainties cover the errors.
    EXPECT_NEAR(f.residual_rms_mm, 0.005, 0.0005);
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const auto& s = f.sensors[i];
      EXPECT_LT(s.direction_std_deg, 0.003);
      EXPECT_LT(s.lateral_std_mm, 0.004);
      EXPECT_LT(s.zero_std_mm, 0.001);
      const double dir_err = sdk::rad2deg(std::acos(std::clamp(s.fitted.direction.dot(truth[i].direction), -1.0, 1.0)));
      EXPECT_LT(dir_err, 5.0 * s.direction_std_deg);
    }
    EXPECT_LT(f.tilt_rx_std_deg, 0.001);
    EXPECT_LT(f.tilt_ry_std_deg, 0.001);
  }
}
