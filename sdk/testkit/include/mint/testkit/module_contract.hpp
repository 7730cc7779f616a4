#pragma once
// Contract test kit for module plugins (header-only, GoogleTest): a thin wrapper over
// module_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// A module that reads other modules' channels gets them through the options, as
// `mint plugin-check --channel` does (opt.inputs).
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   mint::testkit::ModuleContractOptions opt;
//   opt.inputs = {{"perp.square", 1.0}};
//   mint::testkit::ModuleUnderTest mut{
//       [&] { return host.make<mint::sdk::Module>(*mint_plugin_info(), "{depth_mm: 2}", "drill"); },
//       &host.channels, "drill"};
//   mint::testkit::check_module_contract(mut, opt);
#include <mint/testkit/gtest_report.hpp>
#include <mint/testkit/module_checks.hpp>

namespace mint::testkit {

inline void check_module_contract(const ModuleUnderTest& mut, const ModuleContractOptions& opt = {}) {
  SCOPED_TRACE("module contract");
  expect_checks_passed(module_checks(mut, opt));
}

}  // namespace mint::testkit
