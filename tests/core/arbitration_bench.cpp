// The per-module cost of arbitration in the cycle: masking an increment to its claims in its
// pivot frame (core/arbitration.hpp), for a perpendicularity-like increment (rx, ry about a
// pivot 600 mm out) and for a module claiming all six (no work); and the interlocks before it.
#include <mint/core/arbitration.hpp>
#include <mint/core/interlocks.hpp>
#include <mint/sdk/channel_host.hpp>
#include <mint/sdk/geometry.hpp>

#include <benchmark/benchmark.h>

#include <array>
#include <string>
#include <vector>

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

// The interlocks stage (core/interlocks.hpp): the conditions on this tick's channels, over a
// 100-channel table; range(0) rules of two terms each, every rule holding one of 4 modules.
void BM_InterlocksEvaluate(benchmark::State& state) {
  sdk::Channels channels;
  for (int i = 0; i < 100; ++i) channels.add("m" + std::to_string(i % 4) + ".c" + std::to_string(i));
  for (sdk::ChannelId i = 0; i < 100; ++i)
    sdk::ChannelHost::set(channels, i, 1.0);  // every rule active: the worst case
  std::vector<core::InterlockEntry> entries;
  for (int r = 0; r < state.range(0); ++r)
    entries.push_back({"m0.c" + std::to_string(4 * r) + " == 1 and m1.c" + std::to_string(4 * r + 1) + " < 2.5",
                       {"m" + std::to_string(r % 4)},
                       sdk::Params::parse("{}", "bench")});
  const std::vector<std::string> modules{"m0", "m1", "m2", "m3"};
  core::Interlocks interlocks(entries, channels, modules);
  std::array<char, 4> held{};
  for (auto _ : state) {
    interlocks.evaluate(channels, held);
    benchmark::DoNotOptimize(held);
  }
}
BENCHMARK(BM_InterlocksEvaluate)->Arg(1)->Arg(8);
