// The SDK's sensor contract against acme_laser, compiled into this test (no loader needed).
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/sensor_contract.hpp>

#include <gtest/gtest.h>

#include <string>

extern "C" const mint::sdk::PluginInfo* mint_plugin_info();

TEST(AcmeLaser, MeetsTheSensorContract) {
  mint::testkit::LocalHost host;
  int n = 0;
  mint::testkit::SensorContractOptions opt;
  opt.services = &host.services;  // the step response through `source: sim`
  mint::testkit::check_sensor_contract(
      [&](const std::string& source) {
        std::string params = "{source: ";
        params += source;
        params += "}";
        return host.make<mint::sdk::DistanceSensor>(*mint_plugin_info(), params, "S" + std::to_string(n++));
      },
      opt);
}

TEST(AcmeLaser, ReadsAFixedTargetWithinItsNoise) {
  mint::testkit::LocalHost host;
  auto s = host.make<mint::sdk::DistanceSensor>(
      *mint_plugin_info(), "{source: {kind: fixed, distance_mm: 120}, noise_std_mm: 0, linearity_mm: 0, adc_bits: 0}");
  ASSERT_EQ(s->mount({"S1", mint::sdk::Pose::Identity(), mint::sdk::Pose::Identity()}), mint::sdk::Result::ok);
  ASSERT_EQ(s->activate(), mint::sdk::Result::ok);
  mint::sdk::DistanceSample out;
  ASSERT_EQ(s->sample(12'000'000, out), mint::sdk::Result::ok);
  // No noise, no linearity error, an ideal input: the true distance on the 5 um grid, through
  // the 4-20 mA output and back.
  EXPECT_NEAR(out.distance_mm, 120.0, 1e-9);
}
