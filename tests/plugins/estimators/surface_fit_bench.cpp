// surface_fit's estimate with six sensors (goal: p99 <= 5 us): each call timed, the p50 and p99
// reported as counters beside Google Benchmark's mean. Run: build/bin/mint_surface_fit_bench
#include <mint/sdk/estimator.hpp>
#include <mint/testkit/estimator_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace mint;

mint::testing::PluginHost& host() {
  static mint::testing::PluginHost h;
  return h;
}

// Six sensors on two rings round the drilling point (configs/wing_sim.yaml's layout).
std::vector<sdk::Beam> six_sensors() {
  std::vector<sdk::Beam> b;
  for (int k = 0; k < 3; ++k) {
    const double a = (90 + 120 * k) * M_PI / 180, c = (30 + 120 * k) * M_PI / 180;
    b.push_back(sdk::Beam{{15 * std::cos(a), 15 * std::sin(a), 0}, {0, 0, 1}});
    b.push_back(sdk::Beam{{25 * std::cos(c), 25 * std::sin(c), 0}, {0, 0, 1}});
  }
  return b;
}

void surface_fit(benchmark::State& state, const std::string& params, testkit::CurvedSkin skin) {
  auto e = host().make<sdk::Estimator>("surface_fit", params);
  const auto beams = six_sensors();
  std::string why;
  const std::vector<double> sigma(beams.size(), 0.002);
  if (e->set_drill_point(sdk::Vec3::Zero(), &why) != sdk::Result::ok ||
      e->set_geometry(beams, &why) != sdk::Result::ok || e->set_noise(sigma) != sdk::Result::ok) {
    state.SkipWithError(why.c_str());
    return;
  }
  std::vector<std::vector<double>> inputs;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (int i = 0; i < 16; ++i)
    inputs.push_back(testkit::distances_to_skin(beams, skin, sdk::Vec3::Zero(), 80, u(rng), u(rng)));
  sdk::PlaneEstimate out;
  std::vector<double> ns;
  ns.reserve(1 << 20);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(e->estimate(inputs[i++ & 15], out));
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(out);
    if (ns.size() < ns.capacity()) ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  std::sort(ns.begin(), ns.end());
  if (!ns.empty()) {
    state.counters["p50_us"] = ns[ns.size() / 2] * 1e-3;
    state.counters["p99_us"] = ns[ns.size() * 99 / 100] * 1e-3;
  }
}

using K = testkit::CurvedSkin::Kind;
void BM_surface_fit_quadric_6(benchmark::State& s) { surface_fit(s, "{ model: quadric }", {K::sphere, 1500, true}); }
void BM_surface_fit_plane_6(benchmark::State& s) { surface_fit(s, "{ model: plane }", {K::cylinder_y, 2000, true}); }
void BM_surface_fit_cylinder_known_6(benchmark::State& s) {
  surface_fit(s, "{ model: cylinder, radius_mm: 2000, axis: y }", {K::cylinder_y, 2000, true});
}
void BM_surface_fit_sphere_fitted_6(benchmark::State& s) {
  surface_fit(s, "{ model: sphere }", {K::sphere, 1500, true});
}

BENCHMARK(BM_surface_fit_quadric_6);
BENCHMARK(BM_surface_fit_plane_6);
BENCHMARK(BM_surface_fit_cylinder_known_6);
BENCHMARK(BM_surface_fit_sphere_fitted_6);

}  // namespace

BENCHMARK_MAIN();
