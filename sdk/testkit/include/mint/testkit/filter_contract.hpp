#pragma once
// Contract test kit for filter plugins (header-only, GoogleTest): a thin wrapper over
// filter_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   auto f = host.make<mint::sdk::Filter>(*mint_plugin_info(), "{tau_ms: 20}");
//   mint::testkit::expect_filter_contract(*f);
#include <mint/testkit/filter_checks.hpp>
#include <mint/testkit/gtest_report.hpp>

namespace mint::testkit {

inline void expect_filter_contract(sdk::Filter& f, double period_s = 0.012,
                                   CountAllocations count_allocations = nullptr) {
  SCOPED_TRACE("filter contract");
  expect_checks_passed(filter_checks(f, period_s, count_allocations));
}

}  // namespace mint::testkit
