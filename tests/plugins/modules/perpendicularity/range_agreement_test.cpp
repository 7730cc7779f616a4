// One range check: what each sensor plugin says about a reading at its range ends (its status)
// and what the module's fault detector says (out_of_range or not) agree on every tick. Before,
// a reading at the far end was `valid` for the sensor and `out_of_range` for the module on most
// ticks (noise and the linearity error carry it past the end; a 4-20 mA output goes to 20.5 mA).
#include "fault_detector.hpp"

#include <support/plugin_fixture.hpp>

#include <mint/sdk/sensor.hpp>

#include <gtest/gtest.h>

#include <string>

using namespace mint;
using perpendicularity::DetectorSettings;
using perpendicularity::FaultCode;
using perpendicularity::SensorFaultDetector;

namespace {
struct Counts {
  int valid = 0, disagreements = 0;
};

Counts run_at(const std::string& plugin, double mm, const std::string& preset) {
  mint::testing::PluginHost host;
  auto sensor = host.make<sdk::DistanceSensor>(
      plugin, "{ source: { kind: fixed, distance_mm: " + std::to_string(mm) + " }, preset: " + preset + " }",
      "perp.S1");
  const sdk::SensorSpec spec = sensor->spec();
  DetectorSettings ds;
  ds.range_near_mm = spec.range_near_mm;
  ds.range_far_mm = spec.range_far_mm;
  SensorFaultDetector detector(ds);
  sensor->mount({"S1", sdk::Pose::Identity(), sdk::Pose::Identity()});
  EXPECT_EQ(sensor->activate(), sdk::Result::ok);
  Counts c;
  for (int k = 0; k < 2000; ++k) {
    const sdk::TimeNs now = static_cast<sdk::TimeNs>(k) * 12'000'000;
    sdk::DistanceSample s;
    const sdk::Result r = sensor->sample(now, s);
    const bool sensor_in_range = s.status == sdk::Validity::valid;
    const bool module_in_range = detector.check(s, r, now) != FaultCode::out_of_range;
    c.valid += sensor_in_range ? 1 : 0;
    c.disagreements += sensor_in_range != module_in_range ? 1 : 0;
  }
  sensor->deactivate();
  return c;
}
}  // namespace

TEST(RangeAgreement, SensorStatusAndModuleAgreeAtTheRangeEnds) {
  for (const std::string plugin : {"leuze_odsl8", "banner_q50", "wenglor_cp08"}) {
    mint::testing::PluginHost host;
    const auto spec = host.make<sdk::DistanceSensor>(plugin, "{ source: { kind: fixed, distance_mm: 100 } }")->spec();
    for (const double end : {spec.range_near_mm, spec.range_far_mm}) {
      const Counts c = run_at(plugin, end, "datasheet");
      EXPECT_EQ(c.disagreements, 0) << plugin << " at " << end << " mm";
      // At an end the noise puts readings on both sides: both kinds of tick were seen.
      EXPECT_GT(c.valid, 0) << plugin << " at " << end << " mm";
      EXPECT_LT(c.valid, 2000) << plugin << " at " << end << " mm";
    }
  }
}
