// Cost of the metrology core's cycle calls (goal: an estimate in at most 1 us).
#include <mint/sdk/compensator.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/filter.hpp>
#include <mint/testkit/estimator_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace mint;

mint::testing::PluginHost& host() {
  static mint::testing::PluginHost h;
  return h;
}

void estimate(benchmark::State& state, const std::string& name, std::vector<sdk::Beam> beams) {
  auto e = host().make<sdk::Estimator>(name);
  std::string why;
  if (e->set_geometry(beams, &why) != sdk::Result::ok) {
    state.SkipWithError(why.c_str());
    return;
  }
  // a few planes so the branch predictor does not learn one input
  std::vector<std::vector<double>> inputs;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  for (int i = 0; i < 16; ++i)
    inputs.push_back(testkit::distances_to_plane(beams, {0, 0, 60}, testkit::tilted_normal(u(rng), u(rng))));
  sdk::PlaneEstimate out;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(e->estimate(inputs[i++ & 15], out));
    benchmark::DoNotOptimize(out);
  }
}

void BM_vectorial(benchmark::State& s) { estimate(s, "vectorial", testkit::orthogonal_layout(20, 20)); }
void BM_tangent(benchmark::State& s) { estimate(s, "tangent", testkit::orthogonal_layout(20, 20)); }
void BM_plane_fit_3(benchmark::State& s) { estimate(s, "plane_fit", testkit::orthogonal_layout(20, 20)); }
void BM_plane_fit_4(benchmark::State& s) {
  auto beams = testkit::orthogonal_layout(20, 20);
  beams.push_back(sdk::Beam{{20, 20, 0}, {0, 0, 1}});
  estimate(s, "plane_fit", beams);
}

void BM_kalman_3_channels(benchmark::State& state, const std::string& params) {
  auto f = host().make<sdk::Filter>("kalman", params);
  f->prepare(3, 0.012);
  std::array<sdk::DistanceSample, 3> in{}, out{};
  std::mt19937_64 rng(2);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::array<std::array<sdk::DistanceSample, 3>, 16> inputs{};
  for (auto& row : inputs)
    for (auto& s : row) s = sdk::DistanceSample{50.0 + noise(rng), 1e-4, 0, sdk::Validity::valid};
  std::size_t i = 0;
  for (auto _ : state) {
    in = inputs[i++ & 15];
    benchmark::DoNotOptimize(f->update(in, out));
    benchmark::DoNotOptimize(out);
  }
}

void BM_compensator(benchmark::State& state, const std::string& name, const std::string& params) {
  auto c = host().make<sdk::Compensator>(name, params);
  sdk::CompensatorInput in;
  in.period_s = 0.012;
  in.delay_cycles = 2;
  std::array<sdk::Vec3, 16> errors;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (auto& e : errors) e = sdk::Vec3(u(rng), u(rng), 0.0);
  sdk::Vec3 inc;
  std::size_t i = 0;
  for (auto _ : state) {
    in.error_rad = in.measured_error_rad = errors[i++ & 15];
    benchmark::DoNotOptimize(c->compensate(in, inc));
    benchmark::DoNotOptimize(inc);
  }
}

}  // namespace

BENCHMARK(BM_vectorial);
BENCHMARK(BM_tangent);
BENCHMARK(BM_plane_fit_3);
BENCHMARK(BM_plane_fit_4);
BENCHMARK_CAPTURE(BM_kalman_3_channels, constant_velocity, std::string("{}"));
BENCHMARK_CAPTURE(BM_kalman_3_channels, constant_position, std::string("{model: constant_position}"));
BENCHMARK_CAPTURE(BM_compensator, unity_saturation, std::string("unity_saturation"),
                  std::string("{max_step_deg: 0.1, deadband_deg: [0.5, 1.5]}"));
BENCHMARK_CAPTURE(BM_compensator, pi, std::string("pi"), std::string("{max_step_deg: 0.1, kp: 0.6, ki: 1}"));
BENCHMARK_CAPTURE(BM_compensator, deadbeat, std::string("deadbeat"),
                  std::string("{max_step_deg: 0.1, max_accel_deg_per_s2: 100}"));
BENCHMARK_CAPTURE(BM_compensator, deadbeat_internal, std::string("deadbeat"),
                  std::string("{max_step_deg: 0.1, prediction: internal}"));

BENCHMARK_MAIN();
