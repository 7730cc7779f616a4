// mint rt-check: can this PC hold the cycle? Runs mint's own scheduler with the real-time
// settings `mint run` would use for the configuration and a synthetic load, then prints the
// wake-up latency, missed cycles, a histogram, a verdict for the period (and for 4 ms) and the
// system checks (docs/deployment.md).
#include "commands.hpp"

#include <mint/core/config.hpp>
#include <mint/core/realtime.hpp>
#include <mint/core/rt_check.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

namespace mint::app {

namespace {

constexpr std::int64_t k4ms = 4'000'000;

struct RtCheckArgs {
  std::string config;
  std::vector<std::string> sets;
  std::optional<double> period_ms;
  std::string duration = "60s";
  std::optional<int> priority, cpu;
  double work_us = 100;
  bool no_lock = false, json = false;
  std::string samples;  // write every cycle's wake-up and end (µs) here
};

struct RtCheckRun {
  std::int64_t period_ns = 12'000'000;
  std::int64_t work_ns = 0;
  std::uint64_t cycles = 0;
  core::RtCheckSettings settings{80, -1, true};
  std::string source = "defaults";    // where the settings came from
  std::vector<std::string> warnings;  // what apply_realtime could not apply
  bool realtime_applied = false;
};

// The settings `mint run` would use for the configuration (its cycle: block), then the flags.
RtCheckRun plan(const RtCheckArgs& a) {
  RtCheckRun r;
  if (!a.config.empty()) {
    std::vector<core::Override> overrides;
    for (const auto& s : a.sets) overrides.push_back(core::parse_override(s));
    const core::RunConfig cfg = core::load_config(a.config, overrides);
    r.period_ns = cfg.cycle.period_ns;
    r.settings = {cfg.cycle.realtime.priority, cfg.cycle.realtime.cpu, cfg.cycle.realtime.lock_memory};
    r.source = cfg.file;
  }
  if (a.period_ms) r.period_ns = static_cast<std::int64_t>(*a.period_ms * 1e6 + 0.5);
  if (a.priority) r.settings.priority = *a.priority;
  if (a.cpu) r.settings.cpu = *a.cpu;
  if (a.no_lock) r.settings.lock_memory = false;
  r.work_ns = static_cast<std::int64_t>(a.work_us * 1e3);
  const double seconds = parse_duration_s(a.duration);
  r.cycles = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(seconds * 1e9 / static_cast<double>(r.period_ns)));
  return r;
}

std::string settings_text(const core::RtCheckSettings& s) {
  return fmt::format("{}, {}, {}", s.priority > 0 ? fmt::format("SCHED_FIFO {}", s.priority) : "normal scheduling",
                     s.cpu >= 0 ? fmt::format("pinned to CPU {}", s.cpu) : "not pinned",
                     s.lock_memory ? "memory locked" : "memory not locked");
}

std::string ms_text(std::int64_t ns) { return fmt::format("{:g} ms", static_cast<double>(ns) * 1e-6); }

void print_figures(const core::RtFigures& f) {
  auto line = [](const char* what, const core::LatencyStats::Summary& s) {
    fmt::print("{:<34} p50 {:>7.0f}  p99 {:>7.0f}  p99.9 {:>7.0f}  max {:>7.0f} us\n", what, s.p50, s.p99, s.p999,
               s.max);
  };
  line("wake-up latency (deadline->wake)", f.wake_us);
  line("cycle end (deadline->load done)", f.end_us);
  fmt::print("cycles: {}  missed cycles: {}  overruns: {}\n", f.cycles, f.missed_cycles, f.overruns);
  fmt::print("wake-up latency histogram:\n");
  std::uint64_t peak = 1;
  for (auto c : f.histogram) peak = std::max(peak, c);
  for (std::size_t i = 0; i < f.histogram.size(); ++i) {
    const std::string bin = i < core::kRtHistogramBoundsUs.size()
                                ? fmt::format(" < {:>5.0f} us", core::kRtHistogramBoundsUs[i])
                                : fmt::format(">= {:>5.0f} us", core::kRtHistogramBoundsUs.back());
    const auto bar =
        static_cast<std::size_t>(std::ceil(40.0 * static_cast<double>(f.histogram[i]) / static_cast<double>(peak)));
    fmt::print("  {}  {:>8}{}\n", bin, f.histogram[i], bar > 0 ? "  " + std::string(bar, '#') : "");
  }
}

nlohmann::json summary_json(const core::LatencyStats::Summary& s) {
  auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"p50", num(s.p50)},   {"p99", num(s.p99)}, {"p999", num(s.p999)}, {"max", num(s.max)},
          {"mean", num(s.mean)}, {"min", num(s.min)}, {"count", s.count}};
}

nlohmann::json report_json(const RtCheckRun& r, const core::RtFigures& f, const std::vector<core::RtVerdict>& verdicts,
                           const std::vector<core::SystemCheck>& checks) {
  nlohmann::json j;
  j["period_ms"] = static_cast<double>(r.period_ns) * 1e-6;
  j["work_us"] = static_cast<double>(r.work_ns) * 1e-3;
  j["settings"] = {{"priority", r.settings.priority},
                   {"cpu", r.settings.cpu},
                   {"lock_memory", r.settings.lock_memory},
                   {"from", r.source}};
  j["realtime_applied"] = r.realtime_applied;
  j["warnings"] = r.warnings;
  j["cycles"] = f.cycles;
  j["missed_cycles"] = f.missed_cycles;
  j["overruns"] = f.overruns;
  j["wake_us"] = summary_json(f.wake_us);
  j["end_us"] = summary_json(f.end_us);
  for (std::size_t i = 0; i < f.histogram.size(); ++i)
    j["histogram"].push_back(
        {{"below_us", i < core::kRtHistogramBoundsUs.size() ? nlohmann::json(core::kRtHistogramBoundsUs[i])
                                                            : nlohmann::json(nullptr)},
         {"count", f.histogram[i]}});
  for (const auto& v : verdicts)
    j["verdicts"].push_back({{"period_ms", static_cast<double>(v.period_ns) * 1e-6},
                             {"verdict", core::to_string(v.level)},
                             {"reason", v.reason}});
  for (const auto& c : checks)
    j["system"].push_back(
        {{"check", c.name}, {"status", core::to_string(c.status)}, {"value", c.value}, {"advice", c.advice}});
  return j;
}

void print_report(const core::RtFigures& f, const std::vector<core::RtVerdict>& verdicts,
                  const std::vector<core::SystemCheck>& checks) {
  print_figures(f);
  for (const auto& v : verdicts)
    fmt::print("verdict for {}: {}: {}\n", ms_text(v.period_ns), core::to_string(v.level), v.reason);
  fmt::print("system:\n");
  for (const auto& c : checks) {
    fmt::print("  {:<5} {:<14} {}\n", core::to_string(c.status), c.name, c.value);
    if (!c.advice.empty()) fmt::print("        {:<14} -> {}\n", "", c.advice);
  }
}

void write_samples(const std::string& file, const core::RtRecorder& recorder) {
  std::ofstream out(file);
  out << "# wake_us end_us (per cycle: deadline to wake-up, deadline to the end of the load)\n";
  for (const auto& [wake, end] : recorder.raw())
    out << fmt::format("{:.1f} {:.1f}\n", static_cast<double>(wake) * 1e-3, static_cast<double>(end) * 1e-3);
  if (!out) throw std::runtime_error("could not write " + file);
}

// Exit status: 0 holds, 3 marginal, 1 does not hold (the verdict for the configured period).
int exit_status(const core::RtVerdict& v) {
  switch (v.level) {
    case core::RtLevel::holds: return kExitOk;
    case core::RtLevel::marginal: return 3;
    case core::RtLevel::does_not_hold: return kExitFailure;
  }
  return kExitFailure;
}

int run_rt_check(const RtCheckArgs& a) {
  RtCheckRun r = plan(a);
  if (!a.json)
    fmt::print("mint rt-check: {} cycles of {} ({:.0f} s), synthetic load {:g} us a cycle; {} ({})\n", r.cycles,
               ms_text(r.period_ns), static_cast<double>(r.cycles) * static_cast<double>(r.period_ns) * 1e-9,
               static_cast<double>(r.work_ns) * 1e-3, settings_text(r.settings), r.source);
  // The same call `mint run` makes on its cycle thread (core/src/run_setup.cpp).
  r.warnings = core::apply_realtime({r.settings.priority, r.settings.cpu, r.settings.lock_memory});
  r.realtime_applied = r.settings.priority > 0;
  for (const auto& w : r.warnings) {
    if (w.find("SCHED_FIFO") != std::string::npos) r.realtime_applied = false;
    if (!a.json) fmt::print(std::cerr, "mint rt-check: warning: {}\n", w);
  }
  if (!a.json && !r.realtime_applied)
    fmt::print("no real-time priority: the figures below are those of normal scheduling\n");
  std::fflush(stdout);
  install_stop_signals();
  core::MonotonicClock clock;
  core::RtRecorder recorder(std::min<std::uint64_t>(r.cycles, 1 << 20));
  if (!a.samples.empty()) recorder.keep_raw(r.cycles);
  const std::uint64_t overruns = core::measure_cycles(clock, r.period_ns, r.work_ns, r.cycles, stop_flag(), recorder);
  const core::RtFigures f = recorder.figures(r.period_ns, overruns);
  std::vector<core::RtVerdict> verdicts{core::judge_rt({f, r.period_ns, r.realtime_applied})};
  if (r.period_ns != k4ms) verdicts.push_back(core::judge_rt({f, k4ms, r.realtime_applied}));
  const auto checks = core::check_system(core::probe_system("/", r.settings.cpu), r.settings);
  if (!a.samples.empty()) write_samples(a.samples, recorder);
  if (a.json) fmt::print("{}\n", report_json(r, f, verdicts, checks).dump(2));
  else print_report(f, verdicts, checks);
  return exit_status(verdicts.front());
}

}  // namespace

void add_rt_check_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<RtCheckArgs>();
  auto* cmd =
      app.add_subcommand("rt-check", "measure whether this PC holds the cycle (wake-up latency, verdict, system)");
  cmd->add_option("config", a->config, "configuration whose cycle: settings to use (period, realtime)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", a->sets, "override a configuration value: key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--period-ms", a->period_ms, "cycle period (default: the config's, else 12)")
      ->check(CLI::Range(0.5, 1000.0));
  cmd->add_option("--duration", a->duration, "how long to measure (default 60s)")->check(duration_validator());
  cmd->add_option("--priority", a->priority, "SCHED_FIFO priority, 0 = normal (default: the config's, else 80)")
      ->check(CLI::Range(0, 99));
  cmd->add_option("--cpu", a->cpu, "pin to this CPU, -1 = not pinned (default: the config's, else -1)");
  cmd->add_option("--work-us", a->work_us, "synthetic load of each cycle, in us (default 100)")
      ->check(CLI::Range(0.0, 1e6));
  cmd->add_flag("--no-lock-memory", a->no_lock, "do not mlockall (default: the config's, else lock)");
  cmd->add_flag("--json", a->json, "print the report as JSON");
  cmd->add_option("--samples", a->samples, "also write every cycle's wake-up and end latency (us) to FILE")
      ->type_name("FILE");
  cmd->footer("Exit status: 0 the period holds, 3 marginal, 1 does not hold, 2 configuration error.");
  cmd->callback([&action, a] { action = [a] { return reporting_errors([&] { return run_rt_check(*a); }); }; });
}

}  // namespace mint::app
