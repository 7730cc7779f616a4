#pragma once
// Contract checks any robot-interface plugin can be run against (GoogleTest, header-only): a
// thin wrapper over robot_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   auto robot = host.make<mint::sdk::RobotInterface>(*mint_plugin_info(), "{max_step_rotation_deg: 0.5}");
//   mint::testkit::RobotContractOptions opt;
//   opt.allocations = mint::testkit::alloc_counter_probe();  // if the test links mint::alloc_counter
//   mint::testkit::check_robot_contract(*robot, opt);
#include <mint/testkit/gtest_report.hpp>
#include <mint/testkit/robot_checks.hpp>

namespace mint::testkit {

inline void check_robot_contract(sdk::RobotInterface& robot, const RobotContractOptions& opt = {}) {
  SCOPED_TRACE("robot contract");
  expect_checks_passed(robot_checks(robot, opt));
}

}  // namespace mint::testkit
