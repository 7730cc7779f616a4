#pragma once
// Contract test kit for module plugins (header-only, GoogleTest): a thin wrapper over
// module_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
//   mint::testing::PluginHost host;
//   mint::testkit::ModuleUnderTest mut{[&] { return host.make<sdk::Module>("drilling_feed", yaml, "drill"); },
//                                      &host.channels, "drill"};
//   mint::testkit::check_module_contract(mut);
//
// A module that reads other modules' channels gets them through the options, as
// `mint plugin-check --channel` does: opt.inputs = {{"perp.square", 1.0}}.
#include <mint/testkit/gtest_report.hpp>
#include <mint/testkit/module_checks.hpp>

namespace mint::testkit {

inline void check_module_contract(const ModuleUnderTest& mut, const ModuleContractOptions& opt = {}) {
  SCOPED_TRACE("module contract");
  expect_checks_passed(module_checks(mut, opt));
}

}  // namespace mint::testkit
