#pragma once
// Contract test kit for compensator plugins (header-only, GoogleTest): a thin wrapper over
// compensator_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   auto c = host.make<mint::sdk::Compensator>(*mint_plugin_info(), "{max_step_deg: 0.1}");
//   mint::testkit::expect_compensator_contract(*c, mint::sdk::deg2rad(0.1));
#include <mint/testkit/compensator_checks.hpp>
#include <mint/testkit/gtest_report.hpp>

namespace mint::testkit {

inline void expect_compensator_contract(sdk::Compensator& c, double configured_max_step_rad,
                                        double outside_deadband_rad = 0.05,
                                        CountAllocations count_allocations = nullptr) {
  SCOPED_TRACE("compensator contract");
  expect_checks_passed(compensator_checks(c, configured_max_step_rad, outside_deadband_rad, count_allocations));
}

}  // namespace mint::testkit
