// The cost of the one clipping rule (mint/sdk/step_limit.hpp) as the cycle pays it: an
// increment within its limit (the common case), one scaled down, a refused one, the core's whole
// CorrectionLimiter (step, step change, total), and the in-flight history (push, walk the last 3).
#include <mint/core/limits.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/history.hpp>
#include <mint/sdk/step_limit.hpp>

#include <benchmark/benchmark.h>

#include <limits>

namespace {

using namespace mint;

// A tilt about a spot 600 mm out, as the perpendicularity module asks for it.
sdk::Pose tilt(double deg) {
  sdk::Pose d = sdk::Pose::Identity();
  d.linear() = Eigen::AngleAxisd(sdk::deg2rad(deg), sdk::Vec3(1, 2, 0).normalized()).toRotationMatrix();
  d.translation() = (sdk::Mat3::Identity() - d.linear()) * sdk::Vec3(4, -6, 600);
  return d;
}

void BM_LimitStepWithin(benchmark::State& state) {
  const sdk::Pose start = tilt(0.3);
  for (auto _ : state) {
    sdk::Pose d = start;
    benchmark::DoNotOptimize(sdk::limit_step(d, {sdk::deg2rad(0.5), 8.0}));
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_LimitStepWithin);

void BM_LimitStepScaled(benchmark::State& state) {
  const sdk::Pose start = tilt(0.8);
  for (auto _ : state) {
    sdk::Pose d = start;
    benchmark::DoNotOptimize(sdk::limit_step(d, {sdk::deg2rad(0.5), 8.0}));
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_LimitStepScaled);

void BM_LimitStepRefused(benchmark::State& state) {
  sdk::Pose start = tilt(0.3);
  start.translation().x() = std::numeric_limits<double>::quiet_NaN();
  for (auto _ : state) {
    sdk::Pose d = start;
    benchmark::DoNotOptimize(sdk::limit_step(d, {sdk::deg2rad(0.5), 8.0}));
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_LimitStepRefused);

// The core's limiter on a stream alternating 0.3 and 0.8 deg requests (within, then scaled and
// rate limited), committed as sent.
void BM_CorrectionLimiterApply(benchmark::State& state) {
  core::LimitsConfig l;
  l.max_step_rotation_rad = sdk::deg2rad(0.5);
  l.max_step_translation_mm = 8.0;
  l.max_step_change_rotation_rad = sdk::deg2rad(1.0);
  l.max_step_change_translation_mm = 16.0;
  l.max_total_rotation_rad = sdk::deg2rad(1e6);
  l.max_total_translation_mm = 1e9;
  core::CorrectionLimiter limiter(l);
  const sdk::Pose a = tilt(0.3), b = tilt(-0.8);
  bool odd = false;
  for (auto _ : state) {
    sdk::Pose d = odd ? b : a;
    odd = !odd;
    benchmark::DoNotOptimize(limiter.apply(d));
    limiter.commit(d);
  }
}
BENCHMARK(BM_CorrectionLimiterApply);

void BM_HistoryPushAndComposeLast3(benchmark::State& state) {
  sdk::History<sdk::Pose, 16> h(sdk::Pose::Identity());
  const sdk::Pose d = tilt(0.1);
  for (int i = 0; i < 16; ++i) h.push(d);
  for (auto _ : state) {
    h.push(d);
    sdk::Pose p = sdk::Pose::Identity();
    for (const sdk::Pose& x : h.last(3)) p = p * x;
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_HistoryPushAndComposeLast3);

}  // namespace
