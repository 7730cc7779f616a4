// The per-module cost of arbitration in the cycle: masking an increment to its claims in its
// pivot frame (core/arbitration.hpp), for a perpendicularity-like increment (rx, ry about a
// pivot 600 mm out) and for a module claiming all six (no work).
#include <mint/core/arbitration.hpp>
#include <mint/sdk/geometry.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace mint;

sdk::Pose increment() {
  sdk::Pose d = sdk::pose_from_kuka({0, 0, 0, 0.0, 0.05, -0.03});
  d.translation() = sdk::Vec3(0.4, -0.7, 0.01);
  return d;
}

void BM_MaskToClaimsPivot(benchmark::State& state) {
  const sdk::Pose start = increment();
  const sdk::Pose pivot = sdk::pose_from_kuka({4, -6, 600, 20, 0, 0});
  const sdk::DofSet claims{sdk::Dof::rx, sdk::Dof::ry};
  for (auto _ : state) {
    sdk::Pose d = start;
    benchmark::DoNotOptimize(core::mask_to_claims(d, pivot, claims));
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_MaskToClaimsPivot);

void BM_MaskToClaimsAll(benchmark::State& state) {
  const sdk::Pose start = increment();
  for (auto _ : state) {
    sdk::Pose d = start;
    benchmark::DoNotOptimize(core::mask_to_claims(d, sdk::Pose::Identity(), sdk::DofSet::all()));
    benchmark::DoNotOptimize(d);
  }
}
BENCHMARK(BM_MaskToClaimsAll);

}  // namespace
