#pragma once
// Contract checks any distance-sensor plugin can be run against (GoogleTest, header-only): a
// thin wrapper over sensor_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   mint::testkit::SensorContractOptions opt;
//   opt.allocations = mint::testkit::alloc_counter_probe();  // if the test links mint::alloc_counter
//   opt.services = &host.services;                           // for the step response through `sim`
//   mint::testkit::check_sensor_contract(
//       [&](const std::string& source) {
//         return host.make<mint::sdk::DistanceSensor>(*mint_plugin_info(), "{source: " + source + "}");
//       },
//       opt);
//
// What is checked: see sensor_checks.hpp. sample()'s duration is recorded as the test property
// worst_sample_time_us, never asserted (no timing assertions in unit tests).
#include <mint/testkit/gtest_report.hpp>
#include <mint/testkit/sensor_checks.hpp>

namespace mint::testkit {

inline void check_sensor_contract(const SensorWithSource& make, const SensorContractOptions& opt = {}) {
  SensorContractOptions o = opt;
  o.strict_timing = false;
  const CheckReport report = sensor_checks(make, o);
  for (const auto& c : report)
    if (c.name.starts_with("sample() returns within")) ::testing::Test::RecordProperty("sample_time", c.message);
  expect_checks_passed(report);
}

}  // namespace mint::testkit
