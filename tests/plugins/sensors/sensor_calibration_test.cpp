// A datasheet sensor's `calibration: { offset_mm, gain }` corrects its readings.
#include <mint/sdk/sensor.hpp>

#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

using namespace mint;

namespace {

constexpr sdk::TimeNs kPeriod = 12'000'000;

// A noiseless Wenglor (digital, continuous) at a fixed true distance.
double reading(const std::string& calibration, double true_mm, double* variance = nullptr) {
  mint::testing::PluginHost host;
  auto s = host.make<sdk::DistanceSensor>(
      "wenglor_cp08",
      "{ source: { kind: fixed, distance_mm: " + std::to_string(true_mm) +
          " }, noise_std_mm: 0.004, linearity_mm: 0, resolution_mm: 0, response_time_ms: 0" + calibration + " }",
      "perp.S1");
  EXPECT_EQ(s->mount({"S1", sdk::Pose::Identity(), sdk::Pose::Identity()}), sdk::Result::ok);
  EXPECT_EQ(s->activate(), sdk::Result::ok);
  sdk::DistanceSample r;
  EXPECT_EQ(s->sample(kPeriod, r), sdk::Result::ok);
  if (variance) *variance = r.variance_mm2;
  return r.distance_mm;
}

}  // namespace

TEST(SensorCalibration, CorrectedIsOffsetPlusGainTimesReading) {
  // The digital output counts 1 um: compare with the uncalibrated reading of the same seed.
  double v0 = 0, v1 = 0;
  const double raw = reading("", 80.0, &v0);
  const double cal = reading(", calibration: { offset_mm: 0.25, gain: 0.998 }", 80.0, &v1);
  EXPECT_NEAR(cal, 0.25 + 0.998 * raw, 1e-12);
  EXPECT_NEAR(v1, 0.998 * 0.998 * v0, 1e-15);
}

TEST(SensorCalibration, BadCalibrationIsAConfigError) {
  mint::testing::PluginHost host;
  try {
    host.make<sdk::DistanceSensor>(
        "wenglor_cp08", "{ source: { kind: fixed, distance_mm: 80 }, calibration: { offset_mm: 0.1, gian: 1 } }",
        "perp.S1");
    FAIL() << "a misspelt key must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("gian"), std::string::npos) << e.what();
  }
  EXPECT_THROW(host.make<sdk::DistanceSensor>(
                   "wenglor_cp08",
                   "{ source: { kind: fixed, distance_mm: 80 }, calibration: { offset_mm: 0.1, gain: 3 } }", "perp.S1"),
               std::exception);
}
