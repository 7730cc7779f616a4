// The YAML snippets and the sensor frame rebuilt from a beam; the plate CSV round trip.
#include "dfp_layout.hpp"

#include <mint/calibration/snippets.hpp>
#include <mint/sdk/params.hpp>

#include <gtest/gtest.h>

using namespace mint;
using namespace mint::calibration;
using namespace mint::calibration::testing;

TEST(Snippets, NominalBeamGivesTheNominalPoseBack) {
  const sdk::Pose mount = sdk::pose_from_kuka({5, -3, 550, 10, 2, -1});
  const sdk::Pose nominal = sdk::pose_from_kuka({20, 0, 1, 30, 0, 0});
  const sdk::Pose f = mount * nominal;
  const sdk::Pose back = module_T_sensor_from_beam(mount, nominal, {f.translation(), f.linear().col(2)});
  EXPECT_TRUE(back.isApprox(nominal, 1e-12));
}

TEST(Snippets, ATurnedBeamKeepsItsTwistAndPointsTheNewWay) {
  const sdk::Pose mount = dfp_mount();
  const sdk::Pose nominal = sdk::pose_from_kuka({20, 0, 0, 45, 0, 0});  // twisted 45 deg about z
  const sdk::Vec3 d = sdk::Vec3(0.01, 0.0, 1.0).normalized();
  const sdk::Pose p = module_T_sensor_from_beam(mount, nominal, {mount * sdk::Vec3(20.1, 0, 0), mount.linear() * d});
  EXPECT_TRUE(p.linear().col(2).isApprox(d, 1e-12));
  EXPECT_NEAR(p.translation().x(), 20.1, 1e-12);
  // The smallest turn about the y axis: the x axis keeps no y component change from nominal.
  EXPECT_NEAR(p.linear().col(0).y(), nominal.linear().col(0).y(), 1e-4);
}

TEST(Snippets, PosesYamlParsesAndHoldsThePoses) {
  PoseFit fit;
  fit.readings = 10;
  for (const auto& b : dfp_flange_beams()) {
    SensorPoseFit s;
    s.fitted = b;
    s.fitted.origin_mm += sdk::Vec3(0.1, 0, 0);
    fit.sensors.push_back(s);
  }
  const std::string y = poses_yaml(dfp_names(), dfp_mount(), dfp_module_T_sensors(), fit, "data.csv");
  const auto p = sdk::Params::parse(y, "snippet.yaml");
  const auto sensors = p.list("sensors");
  ASSERT_EQ(sensors.size(), 3u);
  EXPECT_EQ(sensors[1].string("name"), "S2");
  const auto xyz = sensors[1].child("pose").numbers<3>("xyz_mm");
  EXPECT_NEAR(xyz[0], 20.1, 1e-5);
  EXPECT_NEAR(xyz[2], 0.0, 1e-5);
}

TEST(Snippets, OffsetsYamlParses) {
  OffsetFit f;
  f.sensor = "S2";
  f.offset_mm = -0.25;
  f.gain = 1.0025;
  const auto p = sdk::Params::parse(offsets_yaml({f}, "g.csv"), "o.yaml");
  EXPECT_DOUBLE_EQ(p.child("S2").child("calibration").number("offset_mm"), -0.25);
  EXPECT_DOUBLE_EQ(p.child("S2").child("calibration").number("gain"), 1.0025);
}

TEST(PlateCsv, RoundTripKeepsPosesAndReadings) {
  auto sim = dfp_simulation(dfp_flange_beams());
  sim.tilt_steps = 2;
  sim.slide_steps = 0;
  const auto data = simulate_plate_readings(sim);
  const auto back = plate_readings_from(sdk::parse_csv(plate_csv(data.readings, dfp_names()), "p.csv"), dfp_names());
  ASSERT_EQ(back.size(), data.readings.size());
  for (std::size_t k = 0; k < back.size(); ++k) {
    EXPECT_EQ(back[k].sensor, data.readings[k].sensor);
    EXPECT_NEAR(back[k].reading_mm, data.readings[k].reading_mm, 1e-6);
    EXPECT_TRUE(back[k].base_T_flange.isApprox(data.readings[k].base_T_flange, 1e-7));
  }
  EXPECT_THROW(plate_readings_from(
                   sdk::parse_csv("x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,sensor,reading_mm\n0,0,0,0,0,0,S9,80\n", "p.csv"),
                   dfp_names()),
               CalibrationError);
}
