// mint_fault_soak: runs a configuration offline for N cycles and samples the process's resident
// memory at every 1 % of the run (the runtime's progress callback, off the cycle), then prints
// the figures docs/safety.md quotes. Built like every program here; under the asan preset it is
// the ASan/UBSan soak. Not a ctest (it takes minutes):
//   build-asan/bin/mint_fault_soak configs/faults/soak_sim.yaml 1000000 /tmp/mint-soak
#include <mint/core/runtime.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace {
long rss_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::strtol(line.c_str() + 6, nullptr, 10);
  return -1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s CONFIG CYCLES [OUT_DIR]\n", argv[0]);
    return 2;
  }
  using namespace mint;
  const std::uint64_t cycles = std::strtoull(argv[2], nullptr, 10);
  core::PluginLoader loader(core::PluginLoader::default_search_path({MINT_BUILD_PLUGIN_DIR}));
  core::Runtime rt(core::load_config(argv[1]), loader);
  std::vector<std::pair<std::uint64_t, long>> samples;
  samples.reserve(256);
  core::RunOptions opt;
  opt.out_dir = argc > 3 ? argv[3] : "/tmp/mint-soak";
  opt.quiet = true;
  opt.stop_after.cycles = cycles;
  opt.on_progress = [&](double, std::uint64_t tick) { samples.emplace_back(tick, rss_kb()); };
  const core::RunResult r = rt.run(opt);
  samples.emplace_back(r.cycles, rss_kb());
  long lo = samples.front().second, hi = lo;
  for (const auto& s : samples) lo = std::min(lo, s.second), hi = std::max(hi, s.second);
  auto at = [&](double f) { return samples[static_cast<std::size_t>(f * static_cast<double>(samples.size() - 1))]; };
  std::printf("stop: %s\ncycles: %llu  wall: %.1f s  rows written: %llu  dropped: %llu\n", r.stop_reason.c_str(),
              static_cast<unsigned long long>(r.cycles), r.wall_time_s, static_cast<unsigned long long>(r.rows_written),
              static_cast<unsigned long long>(r.rows_dropped));
  std::printf("fault ticks: %llu  module errors: %llu  limited steps: %llu\n",
              static_cast<unsigned long long>(r.fault_ticks), static_cast<unsigned long long>(r.module_errors),
              static_cast<unsigned long long>(r.limited_steps));
  std::printf("RSS (kB), %zu samples: min %ld  max %ld  at 1%% %ld  25%% %ld  50%% %ld  75%% %ld  end %ld\n",
              samples.size(), lo, hi, at(0.01).second, at(0.25).second, at(0.5).second, at(0.75).second,
              samples.back().second);
  return r.rows_dropped == 0 ? 0 : 1;
}
