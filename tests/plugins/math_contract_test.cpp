// Every in-tree estimator, filter and compensator through the SDK's contract kits.
#include <mint/alloc_counter.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/testkit/compensator_contract.hpp>
#include <mint/testkit/estimator_contract.hpp>
#include <mint/testkit/filter_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

namespace {

using namespace mint;

std::uint64_t count_allocations(void (*fn)(void*), void* context) {
  mint::testing::AllocCounter::start();
  fn(context);
  mint::testing::AllocCounter::stop();
  return mint::testing::AllocCounter::count();
}

// The kits' zero proves something only if the counter sees allocations made inside a plugin
// library: set_geometry writing a long refusal reason into `why` allocates in the plugin's code.
TEST(AllocCounter, SeesAllocationsInsidePlugins) {
  mint::testing::PluginHost host;
  auto e = host.make<sdk::Estimator>("vectorial");
  struct Ctx {
    sdk::Estimator* e;
    std::string why;
  } ctx{e.get(), {}};
  const auto n = count_allocations(
      [](void* c) {
        auto* k = static_cast<Ctx*>(c);
        k->e->set_geometry(testkit::coplanar_layout(), &k->why);
      },
      &ctx);
  EXPECT_GT(ctx.why.size(), 15u);  // beyond the small-string buffer
  EXPECT_GE(n, 1u);
}

TEST(EstimatorContract, Vectorial) {
  mint::testing::PluginHost host;
  auto e = host.make<sdk::Estimator>("vectorial");
  testkit::expect_estimator_contract(*e, testkit::orthogonal_layout(100, 85), 50.0, count_allocations);
  // a non-orthogonal layout it also accepts
  auto f = host.make<sdk::Estimator>("vectorial");
  auto skew = testkit::orthogonal_layout(20, 20);
  skew[1].origin_mm = sdk::Vec3(18, 6, 1);
  skew[2].direction = sdk::Vec3(0.1, -0.05, 1).normalized();
  testkit::expect_estimator_contract(*f, skew, 50.0, count_allocations);
}

TEST(EstimatorContract, Tangent) {
  mint::testing::PluginHost host;
  auto e = host.make<sdk::Estimator>("tangent");
  testkit::expect_estimator_contract(*e, testkit::orthogonal_layout(20, 20), 50.0, count_allocations);
}

TEST(EstimatorContract, PlaneFit) {
  mint::testing::PluginHost host;
  auto e = host.make<sdk::Estimator>("plane_fit");
  testkit::expect_estimator_contract(*e, testkit::orthogonal_layout(100, 85), 50.0, count_allocations);
  auto four = testkit::orthogonal_layout(100, 85);
  four.push_back(sdk::Beam{{100, 85, 0}, {0, 0, 1}});
  auto g = host.make<sdk::Estimator>("plane_fit");
  testkit::expect_estimator_contract(*g, four, 50.0, count_allocations);
}

TEST(FilterContract, Kalman) {
  mint::testing::PluginHost host;
  auto cv = host.make<sdk::Filter>("kalman", "{}");
  testkit::expect_filter_contract(*cv, 0.012, count_allocations);
  auto cp = host.make<sdk::Filter>("kalman", "{model: constant_position}");
  testkit::expect_filter_contract(*cp, 0.012, count_allocations);
}

TEST(CompensatorContract, UnitySaturation) {
  mint::testing::PluginHost host;
  auto c = host.make<sdk::Compensator>("unity_saturation", "{max_step_deg: 0.1}");
  testkit::expect_compensator_contract(*c, sdk::deg2rad(0.1), 0.05, count_allocations);
  auto d = host.make<sdk::Compensator>("unity_saturation", "{max_step_deg: 0.1, deadband_deg: [0.5, 1.5]}");
  testkit::expect_compensator_contract(*d, sdk::deg2rad(0.1), sdk::deg2rad(2.0), count_allocations);
}

TEST(CompensatorContract, Pi) {
  mint::testing::PluginHost host;
  auto c = host.make<sdk::Compensator>("pi", "{max_step_deg: 0.1, kp: 0.6, ki: 1.5}");
  testkit::expect_compensator_contract(*c, sdk::deg2rad(0.1), 0.05, count_allocations);
}

TEST(CompensatorContract, Deadbeat) {
  mint::testing::PluginHost host;
  for (const char* params :
       {"{max_step_deg: 0.1}", "{max_step_deg: 0.1, gain: 0.4, max_accel_deg_per_s2: 50}",
        "{max_step_deg: 0.1, prediction: internal}", "{max_step_deg: 0.1, gain: 0.3, fine_band_deg: 0.05}"}) {
    SCOPED_TRACE(params);
    auto c = host.make<sdk::Compensator>("deadbeat", params);
    testkit::expect_compensator_contract(*c, sdk::deg2rad(0.1), 0.05, count_allocations);
  }
}

}  // namespace
