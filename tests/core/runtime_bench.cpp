// Speed of the whole runtime with the in-tree plugins (docs/performance.md has the figures):
//  - BM_CoreOverheadNoop: configs/bench/noop_sim.yaml (sim robot + a module that does nothing),
//    offline clock. Reports the core's "cycle" stage (modules + merge + limits + send) and the
//    whole tick (start of one loop iteration to the next: receive, cycle, row copy, recorder push).
//  - BM_PrototypeExperimentRun: configs/prototype_sim.yaml to the pattern's end (50 417 ticks,
//    605 s simulated), the run() call as `mint experiment` makes it, plots excluded.
//  - BM_PerpendicularityUpdate: one update() of the prototype's module (3 sensors, Kalman,
//    vectorial + tangent and plane_fit shadows, correction, compensator) per iteration, with the
//    sim robot's receive/send around it untimed.
// Percentiles are nearest-rank over every tick (core::LatencyStats).
#include <mint/core/config.hpp>
#include <mint/core/loader.hpp>
#include <mint/core/plugin_host.hpp>
#include <mint/core/runtime.hpp>
#include <mint/core/stats.hpp>
#include <mint/sdk/module.hpp>
#include <mint/sdk/robot.hpp>

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include <filesystem>
#include <string>
#include <sys/resource.h>
#include <utility>
#include <vector>

namespace {

using namespace mint;

const std::string kConfigs = std::string(MINT_SOURCE_DIR) + "/configs/";

core::PluginLoader& loader() {
  static core::PluginLoader l({MINT_BUILD_PLUGIN_DIR});
  return l;
}

std::int64_t now_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

std::filesystem::path out_dir(const std::string& name) {
  return std::filesystem::temp_directory_path() / "mint_runtime_bench" / name;
}

// Stamps the start of every tick (the runtime's tick hook); preallocated, never allocates. At
// the first tick and after the last it also reads the cycle thread's CPU time and context
// switches: voluntary ones are sleeps (the offline recorder's push_wait back-pressure),
// involuntary ones preemption by other processes.
struct TickStamps {
  std::vector<std::int64_t> t;
  std::size_t n = 0;
  std::int64_t cpu_start_ns = 0, cpu_end_ns = 0;
  long voluntary_start = 0, voluntary_end = 0, involuntary_start = 0, involuntary_end = 0;
  explicit TickStamps(std::size_t capacity) : t(capacity) {}
  static std::int64_t thread_cpu_ns() noexcept {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  }
  static void hook(std::uint64_t tick, void* self) {
    auto& s = *static_cast<TickStamps*>(self);
    const bool last = tick == core::RunOptions::kAfterLastTick;
    if (tick == 0 || last) {
      rusage ru{};
      getrusage(RUSAGE_THREAD, &ru);
      (last ? s.cpu_end_ns : s.cpu_start_ns) = thread_cpu_ns();
      (last ? s.voluntary_end : s.voluntary_start) = ru.ru_nvcsw;
      (last ? s.involuntary_end : s.involuntary_start) = ru.ru_nivcsw;
    }
    if (s.n < s.t.size()) s.t[s.n++] = now_ns();
  }
  // Ticks longer than `threshold_us` (a push_wait sleep, a preemption) and the time they took.
  std::pair<std::size_t, double> stalls(double threshold_us) const {
    std::size_t count = 0;
    double total_s = 0;
    for (std::size_t i = 1; i < n; ++i) {
      const double us = static_cast<double>(t[i] - t[i - 1]) * 1e-3;
      if (us > threshold_us) ++count, total_s += us * 1e-6;
    }
    return {count, total_s};
  }
  core::LatencyStats::Summary tick_us() const {
    core::LatencyStats st(n + 1);
    for (std::size_t i = 1; i < n; ++i) st.add(static_cast<double>(t[i] - t[i - 1]) * 1e-3);
    return st.summary();
  }
};

const core::StageTiming* stage(const core::RunResult& r, const std::string& name) {
  for (const auto& s : r.stages)
    if (s.name == name) return &s;
  return nullptr;
}

void set_stage_counters(benchmark::State& state, const core::RunResult& r, const std::string& name,
                        const std::string& label) {
  if (const auto* s = stage(r, name)) {
    state.counters[label + "_p50_us"] = s->p50_us;
    state.counters[label + "_p99_us"] = s->p99_us;
    state.counters[label + "_max_us"] = s->max_us;
  }
}

// Runs `config` once per iteration (construction untimed), timing the run() call.
void run_config(benchmark::State& state, const std::string& config, std::vector<core::Override> overrides,
                std::uint64_t cycles, const std::string& module) {
  core::RunResult last;
  core::LatencyStats::Summary ticks{};
  std::pair<std::size_t, double> stalls{};
  double cycle_cpu_s = 0;
  long voluntary = 0, involuntary = 0;
  for (auto _ : state) {
    core::Runtime rt(core::load_config(config, overrides), loader());
    core::RunOptions opt;
    opt.out_dir = out_dir(module);
    opt.quiet = true;
    if (cycles) opt.stop_after.cycles = cycles;
    TickStamps stamps(cycles ? cycles + 2 : 1u << 20);
    opt.tick_hook = &TickStamps::hook;
    opt.tick_hook_user = &stamps;
    const std::int64_t t0 = now_ns();
    last = rt.run(opt);
    state.SetIterationTime(static_cast<double>(now_ns() - t0) * 1e-9);
    ticks = stamps.tick_us();
    stalls = stamps.stalls(100.0);
    cycle_cpu_s = static_cast<double>(stamps.cpu_end_ns - stamps.cpu_start_ns) * 1e-9;
    voluntary = stamps.voluntary_end - stamps.voluntary_start;
    involuntary = stamps.involuntary_end - stamps.involuntary_start;
  }
  state.counters["cycle_thread_cpu_s"] = cycle_cpu_s;
  state.counters["cycle_thread_sleeps"] = static_cast<double>(voluntary);
  state.counters["cycle_thread_preempted"] = static_cast<double>(involuntary);
  state.counters["cycles"] = static_cast<double>(last.cycles);
  state.counters["loop_wall_s"] = last.wall_time_s;  // the tick loop only (RunResult::wall_time_s)
  state.counters["x_realtime"] = last.sim_time_s / last.wall_time_s;
  state.counters["rows_dropped"] = static_cast<double>(last.rows_dropped);
  state.counters["tick_p50_us"] = ticks.p50;
  state.counters["tick_p99_us"] = ticks.p99;
  state.counters["tick_p999_us"] = ticks.p999;
  state.counters["tick_max_us"] = ticks.max;
  state.counters["ticks_over_100us"] = static_cast<double>(stalls.first);
  state.counters["ticks_over_100us_s"] = stalls.second;
  set_stage_counters(state, last, "cycle", "cycle");
  set_stage_counters(state, last, module + ".update", "update");
}

void BM_CoreOverheadNoop(benchmark::State& state) {
  run_config(state, kConfigs + "bench/noop_sim.yaml", {}, static_cast<std::uint64_t>(state.range(0)), "noop");
}
BENCHMARK(BM_CoreOverheadNoop)
    ->Arg(100000)
    ->Iterations(1)
    ->UseManualTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

void BM_PrototypeExperimentRun(benchmark::State& state) {
  run_config(state, kConfigs + "prototype_sim.yaml", {}, 0, "perp");
}
BENCHMARK(BM_PrototypeExperimentRun)
    ->Iterations(1)
    ->UseManualTime()
    ->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);

// One module update per iteration, the robot's receive/send untimed around it.
void BM_PerpendicularityUpdate(benchmark::State& state) {
  const core::RunConfig cfg =
      core::load_config(kConfigs + "prototype_sim.yaml", {{"world.params.stop_at_pattern_end", "false"}});
  sdk::CycleInfo ci;
  ci.period_ns = cfg.cycle.period_ns;
  ci.clock = cfg.cycle.clock;
  ci.seed = cfg.cycle.seed;
  core::PluginHost host(loader(), ci, core::default_logger());
  auto robot = host.create<sdk::RobotInterface>(cfg.robot.plugin, cfg.robot.instance, cfg.robot.params);
  const auto& me = cfg.modules.at(0);
  auto module = host.create<sdk::Module>(me.plugin, me.instance, me.params);
  host.channels().freeze();
  if (!robot || !module || sdk::failed(robot->activate()) || sdk::failed(module->activate())) {
    state.SkipWithError("could not create or activate the prototype's robot and module");
    return;
  }
  sdk::RobotState rs;
  sdk::CycleContext ctx;
  ctx.period_s = static_cast<double>(cfg.cycle.period_ns) * 1e-9;
  ctx.robot = &rs;
  ctx.limits = robot->limits();
  core::LatencyStats st(1u << 21);
  std::uint64_t tick = 0;
  for (auto _ : state) {
    robot->receive(0, rs);
    ctx.tick = tick;
    ctx.now_ns = static_cast<sdk::TimeNs>(tick) * cfg.cycle.period_ns;
    sdk::ModuleOutput out;
    const std::int64_t t0 = now_ns();
    const sdk::Result r = module->update(ctx, out);
    const std::int64_t t1 = now_ns();
    benchmark::DoNotOptimize(r);
    st.add(static_cast<double>(t1 - t0) * 1e-3);
    state.SetIterationTime(static_cast<double>(t1 - t0) * 1e-9);
    sdk::Correction cmd = out.correction;
    if (sdk::succeeded(robot->send(cmd))) ctx.last_sent = cmd.delta;
    ++tick;
  }
  const auto s = st.summary();
  state.counters["update_p50_us"] = s.p50;
  state.counters["update_p99_us"] = s.p99;
  state.counters["update_p999_us"] = s.p999;
  state.counters["update_max_us"] = s.max;
  module->deactivate();
  robot->deactivate();
}
BENCHMARK(BM_PerpendicularityUpdate)->Iterations(50417)->UseManualTime()->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
