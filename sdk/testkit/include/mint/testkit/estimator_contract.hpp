#pragma once
// Contract test kit for estimator plugins (header-only, GoogleTest): a thin wrapper over
// estimator_checks.hpp, which `mint plugin-check` runs without GoogleTest.
//
// Example, compiled by the test docs.snippets (in a function):
//   mint::testkit::LocalHost host;  // the plugin's source compiled into the test
//   auto est = host.make<mint::sdk::Estimator>(*mint_plugin_info(), "{}");
//   mint::testkit::expect_estimator_contract(*est, mint::testkit::orthogonal_layout(20, 20));
#include <mint/testkit/estimator_checks.hpp>
#include <mint/testkit/gtest_report.hpp>

namespace mint::testkit {

inline void expect_estimator_contract(sdk::Estimator& e, const std::vector<sdk::Beam>& layout,
                                      double plane_distance_mm = 50.0, CountAllocations count_allocations = nullptr) {
  SCOPED_TRACE("estimator contract");
  expect_checks_passed(estimator_checks(e, layout, plane_distance_mm, count_allocations));
}

// The curved-skin checks (estimator_checks.hpp) for an estimator set up for that skin.
inline void expect_curved_skin_contract(sdk::Estimator& e, const std::vector<sdk::Beam>& layout, const CurvedSkin& skin,
                                        const sdk::Vec3& drill, double tolerance_rad) {
  SCOPED_TRACE("curved skin contract");
  expect_checks_passed(curved_skin_checks(e, layout, skin, drill, tolerance_rad));
}

}  // namespace mint::testkit
