#pragma once
// Contract checks any world plugin can be run against (GoogleTest, header-only): a thin wrapper
// over world_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   auto world = host.make<mint::sdk::World>(*mint_plugin_info(), "{plane: {xyz_mm: [0, 0, 700]}}", "world");
//   mint::testkit::WorldContractOptions opt;
//   opt.allocations = mint::testkit::alloc_counter_probe();  // if the test links mint::alloc_counter
//   mint::testkit::check_world_contract(*world, host.services, opt);
#include <mint/testkit/gtest_report.hpp>
#include <mint/testkit/world_checks.hpp>

namespace mint::testkit {

inline void check_world_contract(sdk::World& world, const sdk::Services& services,
                                 const WorldContractOptions& opt = {}) {
  SCOPED_TRACE("world contract");
  expect_checks_passed(world_checks(world, services, opt));
}

}  // namespace mint::testkit
