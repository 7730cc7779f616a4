// The fault matrix: every fault kind x every plugin kind where it applies, through the whole
// runtime (sim_kuka + the perpendicularity module, configs/faults/base_sim.yaml). Each case
// checks, from run.csv: the cycle the fault is detected in (latency from its onset), that the
// commanded correction is exactly zero while it lasts, the recorded fault code, and recovery.
#include <mint/core/runtime.hpp>
#include <mint/sdk/module.hpp>

#include <mint/sdk/run_directory.hpp>

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <thread>

#include "support/run_csv.hpp"

using namespace mint;

namespace {

const std::string kBase = std::string(MINT_SOURCE_DIR) + "/configs/faults/base_sim.yaml";
constexpr std::uint64_t kOnset = 50;   // every fault starts at tick 50 (t = 0.6 s)
constexpr std::uint64_t kLength = 10;  // ... and lasts 10 ticks, unless said otherwise
constexpr std::uint64_t kRecover = 5;  // fault_detection.recover_cycles in base_sim.yaml
constexpr std::uint64_t kCycles = 120;

core::PluginLoader& loader() {
  static core::PluginLoader l({MINT_BUILD_PLUGIN_DIR, MINT_FAULT_PLUGIN_DIR});
  return l;
}

// run.csv, with the one figure the matrix asks of every row.
struct Table : test_support::RunCsv {
  // The rotation the core commanded on a tick, deg (all three components).
  double cmd_abs(std::size_t row) const {
    return std::abs(at(row, "core.cmd_rx_deg")) + std::abs(at(row, "core.cmd_ry_deg")) +
           std::abs(at(row, "core.cmd_rz_deg")) + std::abs(at(row, "core.cmd_x_mm")) +
           std::abs(at(row, "core.cmd_y_mm")) + std::abs(at(row, "core.cmd_z_mm"));
  }
};

Table read_csv(const std::filesystem::path& file) { return Table{test_support::read_run_csv(file)}; }

struct RunOutput {
  core::RunResult result;
  Table table;
};

RunOutput run(const std::string& name, std::vector<core::Override> overrides, std::uint64_t cycles = kCycles) {
  core::Runtime rt(core::load_config(kBase, overrides), loader());
  core::RunOptions opt;
  opt.out_dir = std::filesystem::path(MINT_BINARY_DIR) / "test-output" / "faults" / name;
  std::filesystem::remove_all(opt.out_dir);
  opt.quiet = true;
  opt.stop_after.cycles = cycles;
  RunOutput r{rt.run(opt), {}};
  r.table = read_csv(r.result.csv);
  return r;
}

std::string seconds(std::uint64_t ticks) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", static_cast<double>(ticks) * 0.012);
  return b;
}

// The sensor S2's `faults:` list with one fault from kOnset for `length` ticks.
core::Override sensor_fault(const std::string& kind, std::uint64_t length = kLength, const std::string& extra = "") {
  return {"modules[0].params.sensors[1].params.faults",
          "[{kind: " + kind + ", at_s: " + seconds(kOnset) + ", for_s: " + seconds(length) + extra + "}]"};
}

// The figures of one row of the matrix, printed so the run shows them.
struct Observed {
  std::optional<std::uint64_t> detected;   // first tick with the fault channel set
  std::optional<std::uint64_t> recovered;  // first tick after that with it clear again
};

Observed observe(const Table& t, const std::string& channel) {
  Observed o;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const bool f = t.at(r, channel) != 0.0;
    if (f && !o.detected) o.detected = r;
    if (!f && o.detected && !o.recovered) o.recovered = r;
  }
  return o;
}

void report(const std::string& row, const Observed& o, std::uint64_t onset = kOnset) {
  std::printf("fault-matrix | %-34s | detected +%s cycles | recovered at +%s cycles\n", row.c_str(),
              o.detected ? std::to_string(*o.detected - onset).c_str() : "never",
              o.recovered ? std::to_string(*o.recovered - onset).c_str() : "never");
}

// Checks shared by the module-held faults: before the onset the module corrects (non-zero
// command); from detection to recovery the command is exactly zero, core.fault says the module
// reported a fault and <perp>.fault holds `code`; after recovery the module corrects again.
void expect_held_by_module(const RunOutput& r, const std::string& row, double code, std::uint64_t latency,
                           std::uint64_t last_faulty_tick) {
  const Table& t = r.table;
  ASSERT_EQ(t.rows.size(), kCycles) << row;
  const Observed o = observe(t, "perp.fault");
  report(row, o);
  ASSERT_TRUE(o.detected) << row;
  EXPECT_EQ(*o.detected, kOnset + latency) << row;
  EXPECT_EQ(t.at(*o.detected, "perp.fault"), code) << row;
  EXPECT_EQ(t.at(*o.detected, "perp.fault_sensor"), code <= 7 ? 2.0 : 0.0) << row << " (S2 is sensor 2)";
  for (std::uint64_t k = kOnset - 5; k < *o.detected; ++k) EXPECT_GT(t.cmd_abs(k), 0.0) << row << " tick " << k;
  ASSERT_TRUE(o.recovered) << row;
  EXPECT_EQ(*o.recovered, last_faulty_tick + kRecover) << row;
  for (std::uint64_t k = *o.detected; k < *o.recovered; ++k) {
    EXPECT_EQ(t.cmd_abs(k), 0.0) << row << " tick " << k;
    EXPECT_EQ(t.at(k, "core.fault"), static_cast<double>(core::CoreFault::module_fault)) << row << " tick " << k;
    EXPECT_EQ(t.at(k, "perp.state"), static_cast<double>(sdk::ModuleState::fault)) << row << " tick " << k;
  }
  for (std::uint64_t k = *o.recovered; k < *o.recovered + 5; ++k) {
    EXPECT_GT(t.cmd_abs(k), 0.0) << row << " tick " << k << " (corrects again)";
    EXPECT_EQ(t.at(k, "core.fault"), 0.0) << row << " tick " << k;
  }
  EXPECT_EQ(r.result.stop_reason, "completed") << row;
}

}  // namespace

TEST(FaultMatrix, BaseScenarioHasNoFaultAndCorrectsEveryTick) {
  const RunOutput r = run("base", {});
  for (std::size_t k = 0; k < r.table.rows.size(); ++k) {
    EXPECT_EQ(r.table.at(k, "perp.fault"), 0.0) << k;
    EXPECT_EQ(r.table.at(k, "core.fault"), 0.0) << k;
    if (k >= 3) {
      EXPECT_GT(r.table.cmd_abs(k), 0.0) << k;
    }
  }
  EXPECT_EQ(r.result.fault_ticks, 0u);
}

// --- sensor faults (injected in S2 through its `faults:` list) -------------------------------

struct SensorCase {
  const char* kind;
  double code;                       // perp.fault
  std::uint64_t latency;             // cycles from onset to detection
  std::uint64_t length;              // ticks the injection lasts
  std::uint64_t last_faulty_offset;  // last tick (from onset) the detector still sees a fault
  const char* extra;
};

class SensorFaults : public ::testing::TestWithParam<SensorCase> {};

TEST_P(SensorFaults, DetectedHeldRecovered) {
  const SensorCase c = GetParam();
  const RunOutput r = run(std::string("sensor_") + c.kind, {sensor_fault(c.kind, c.length, c.extra)});
  expect_held_by_module(r, std::string("sensor x ") + c.kind, c.code, c.latency, kOnset + c.last_faulty_offset);
  // summary.json names the cause (not only the code of the perp.fault column), and a throwing
  // sample() is counted as the sensor's own fault.
  const mint::sdk::RunDirectory dir(std::filesystem::path(r.result.summary).parent_path());
  // The perpendicularity module's names of its fault codes 0..7 (docs/safety.md).
  const char* const kCauses[] = {"none", "dropout", "not_finite", "out_of_range", "stuck", "jump", "stale", "device"};
  const std::string cause = kCauses[static_cast<int>(c.code)];
  EXPECT_GT(dir.summary_number({"plugins", "perp", "fault_cycles_" + cause}), 0.0) << cause;
  EXPECT_EQ(dir.summary_number({"plugins", "perp", "S2.sample_threw"}),
            std::string(c.kind) == "throw" ? static_cast<double>(c.length) : 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Matrix, SensorFaults,
    ::testing::Values(
        SensorCase{"dropout", 1, 0, kLength, kLength - 1, ""}, SensorCase{"nan", 2, 0, kLength, kLength - 1, ""},
        SensorCase{"inf", 2, 0, kLength, kLength - 1, ""}, SensorCase{"out_of_range", 3, 0, kLength, kLength - 1, ""},
        // the reading of tick 49 repeated: 25 equal readings (stuck_cycles) by tick 49 + 24
        SensorCase{"stuck", 4, 23, 30, 29, ""},
        // +20 mm in one cycle, beyond 800 mm/s (9.6 mm a cycle, 7 sigma of the Banner's
        // reading-to-reading noise): one faulty reading, then consistent ones (a step), so it
        // clears 5 cycles later; it is seen again when the sensor jumps back
        SensorCase{"jump", 5, 0, kLength, 0, ", value_mm: 20"},
        // 12 ms old on its first tick (max_age_ms 18), 24 ms on the second
        SensorCase{"stale", 6, 1, kLength, kLength - 1, ""}, SensorCase{"error", 7, 0, kLength, kLength - 1, ""},
        SensorCase{"throw", 7, 0, kLength, kLength - 1, ""}),
    [](const auto& info) { return std::string(info.param.kind); });

TEST(FaultMatrix, SensorOverrunIsTheModulesOverrun) {
  // S2 spins 5 ms inside sample(); the module's budget is 2 ms: the core drops that tick.
  const RunOutput r =
      run("sensor_overrun", {sensor_fault("overrun", 3, ", busy_ms: 5"), {"modules[0].budget_us", "2000"}});
  const Observed o = observe(r.table, "core.fault");
  report("sensor x overrun (budget_us 2000)", o);
  ASSERT_TRUE(o.detected);
  EXPECT_EQ(*o.detected, kOnset);
  EXPECT_EQ(*o.recovered, kOnset + 3);
  for (std::uint64_t k = kOnset; k < kOnset + 3; ++k) {
    EXPECT_EQ(r.table.at(k, "core.fault"), static_cast<double>(core::CoreFault::module_overrun));
    EXPECT_EQ(r.table.at(k, "core.fault_module"), 1.0);
    EXPECT_EQ(r.table.cmd_abs(k), 0.0) << k;
  }
  EXPECT_GT(r.table.cmd_abs(kOnset + 3), 0.0);
  EXPECT_EQ(r.result.module_overruns, 3u);
  ASSERT_EQ(r.result.module_faults.size(), 1u);
  EXPECT_EQ(r.result.module_faults[0].overruns, 3u);
}

// --- filter, estimator, compensator faults (test plugins inside the module) ------------------

struct SubPluginCase {
  const char* kind;  // filter | estimator | compensator
  const char* mode;  // throw | error | nan | degenerate
  double code;
  // The last tick (from the onset) the module sees the fault. A compensator that gives NaN only
  // when it acts is seen at the onset and again when the module first tries it after 5 clean
  // cycles (+5); every other fault is seen on each of its 10 ticks (+9).
  std::uint64_t last_seen = kLength - 1;
};

class SubPluginFaults : public ::testing::TestWithParam<SubPluginCase> {};

TEST_P(SubPluginFaults, DetectedHeldRecovered) {
  const SubPluginCase c = GetParam();
  const std::string kind = c.kind;
  // The estimator is called twice a tick (raw distances, then filtered): count its calls so.
  const std::uint64_t per_tick = kind == "estimator" ? 2 : 1;
  const std::string params = "{ mode: " + std::string(c.mode) + ", at_call: " + std::to_string(kOnset * per_tick) +
                             ", for_calls: " + std::to_string(kLength * per_tick) + " }";
  std::vector<core::Override> o{{"modules[0].params." + kind, "{ plugin: faulty, params: " + params + " }"}};
  const RunOutput r = run(kind + "_" + c.mode, o);
  expect_held_by_module(r, kind + " x " + c.mode, c.code, 0, kOnset + c.last_seen);
}

INSTANTIATE_TEST_SUITE_P(Matrix, SubPluginFaults,
                         ::testing::Values(SubPluginCase{"filter", "throw", 8}, SubPluginCase{"filter", "error", 8},
                                           SubPluginCase{"filter", "nan", 8}, SubPluginCase{"estimator", "throw", 9},
                                           SubPluginCase{"estimator", "error", 9}, SubPluginCase{"estimator", "nan", 9},
                                           SubPluginCase{"estimator", "degenerate", 9},
                                           SubPluginCase{"compensator", "throw", 10},
                                           SubPluginCase{"compensator", "error", 10},
                                           SubPluginCase{"compensator", "nan", 10, kRecover}),
                         [](const auto& info) { return std::string(info.param.kind) + "_" + info.param.mode; });

// --- module faults, contained by the core, with each on_fault policy --------------------------

namespace {
std::vector<core::Override> faulty_module(const std::string& mode, const std::string& policy,
                                          const std::string& extra = "") {
  return {{"modules", "[{ name: mod, plugin: faulty, on_fault: " + policy + extra + ", params: { mode: " + mode +
                          ", at_call: " + std::to_string(kOnset) + ", for_calls: " + std::to_string(kLength) +
                          ", busy_ms: 5 } }]"}};
}
}  // namespace

struct ModuleCase {
  const char* mode;
  core::CoreFault fault;
  const char* extra;
};

class ModuleFaults : public ::testing::TestWithParam<ModuleCase> {};

TEST_P(ModuleFaults, HoldZeroesTheFaultyTicksOnly) {
  const ModuleCase c = GetParam();
  const RunOutput r = run(std::string("module_") + c.mode, faulty_module(c.mode, "hold", c.extra));
  const Table& t = r.table;
  const Observed o = observe(t, "core.fault");
  report(std::string("module x ") + c.mode + " (hold)", o);
  ASSERT_TRUE(o.detected);
  EXPECT_EQ(*o.detected, kOnset);
  ASSERT_TRUE(o.recovered);
  EXPECT_EQ(*o.recovered, kOnset + kLength);
  for (std::uint64_t k = 0; k < kCycles; ++k) {
    const bool faulty = k >= kOnset && k < kOnset + kLength;
    EXPECT_EQ(t.at(k, "core.fault"), faulty ? static_cast<double>(c.fault) : 0.0) << k;
    EXPECT_EQ(t.at(k, "core.fault_module"), faulty ? 1.0 : 0.0) << k;
    if (faulty) {
      EXPECT_EQ(t.cmd_abs(k), 0.0) << k;
    } else {
      EXPECT_NEAR(t.at(k, "core.cmd_rz_deg"), 0.01, 1e-9) << k;  // the module's own step
    }
  }
  EXPECT_EQ(r.result.fault_ticks, kLength);
  EXPECT_EQ(r.result.stop_reason, "completed");
}

INSTANTIATE_TEST_SUITE_P(Matrix, ModuleFaults,
                         ::testing::Values(ModuleCase{"throw", core::CoreFault::module_threw, ""},
                                           ModuleCase{"error", core::CoreFault::module_error, ""},
                                           ModuleCase{"nan", core::CoreFault::module_invalid, ""},
                                           ModuleCase{"overrun", core::CoreFault::module_overrun, ", budget_us: 2000"}),
                         [](const auto& info) { return std::string(info.param.mode); });

TEST(FaultMatrix, DeactivatePolicyStopsCallingTheModule) {
  const RunOutput r = run("module_deactivate", faulty_module("throw", "deactivate"));
  for (std::uint64_t k = kOnset; k < kCycles; ++k) EXPECT_EQ(r.table.cmd_abs(k), 0.0) << k;
  EXPECT_EQ(r.table.at(kOnset, "core.fault"), static_cast<double>(core::CoreFault::module_threw));
  EXPECT_EQ(r.table.at(kOnset + 1, "core.fault"), 0.0) << "no longer called, so no longer failing";
  ASSERT_EQ(r.result.module_faults.size(), 1u);
  EXPECT_TRUE(r.result.module_faults[0].deactivated);
  EXPECT_EQ(r.result.module_faults[0].threw, 1u);
  EXPECT_EQ(r.result.stop_reason, "completed");
}

TEST(FaultMatrix, StopPolicyEndsTheRunOnTheFaultyTick) {
  const RunOutput r = run("module_stop", faulty_module("error", "stop"));
  EXPECT_EQ(r.result.cycles, kOnset + 1);
  EXPECT_EQ(r.table.rows.size(), kOnset + 1) << "the faulty tick is recorded";
  EXPECT_EQ(r.table.cmd_abs(kOnset), 0.0);
  EXPECT_EQ(r.result.stop_reason, "module mod: update failed (on_fault: stop)");
  std::ifstream in(r.result.summary);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_NE(ss.str().find("\"on_fault\": \"stop\""), std::string::npos);
}

// --- the watchdog ------------------------------------------------------------------------------

TEST(FaultMatrix, WatchdogStopsTheRobotWhenASensorHangs) {
  // S2 sleeps 400 ms in sample() at tick 50; offline the watchdog allows 50 ms here.
  const RunOutput r = run("watchdog", {sensor_fault("stall", 1, ", busy_ms: 400"), {"cycle.watchdog_ms", "50"}});
  EXPECT_TRUE(r.result.watchdog_tripped);
  EXPECT_EQ(r.result.stop_reason, "watchdog: perp.update did not return within 50 ms; the robot was sent Stop");
  EXPECT_EQ(r.result.cycles, kOnset) << "the stalled tick is not completed, nothing more is sent";
  EXPECT_EQ(r.table.rows.size(), kOnset) << "every completed tick is recorded";
  EXPECT_TRUE(std::filesystem::exists(r.result.summary));
  std::printf("fault-matrix | %-34s | detected %.1f ms after the stage began (watchdog_ms 50)\n",
              "sensor x stall (watchdog)", r.result.watchdog_detect_ms);
}

TEST(FaultMatrix, WatchdogOnTheRealtimeClockTripsWithinTwoCycles) {
  // Default watchdog on a real clock: 1.5 periods (18 ms), polled every 3 ms.
  // A window of 20 ticks: on a real clock a late tick may skip a shorter one.
  core::Runtime rt(core::load_config(kBase, {{"cycle.clock", "realtime"}, sensor_fault("stall", 20, ", busy_ms: 300")}),
                   loader());
  core::RunOptions opt;
  opt.out_dir = std::filesystem::path(MINT_BINARY_DIR) / "test-output" / "faults" / "watchdog_rt";
  opt.quiet = true;
  opt.stop_after.cycles = 80;
  const auto res = rt.run(opt);
  EXPECT_TRUE(res.watchdog_tripped);
  // On a real clock t = 0.6 s falls on whichever tick is running then: not a fixed tick.
  EXPECT_GT(res.cycles, 0u);
  EXPECT_LT(res.cycles, 80u);
  EXPECT_EQ(res.rows_written, res.cycles);
  EXPECT_GE(res.watchdog_detect_ms, 18.0);
  std::printf("fault-matrix | %-34s | detected %.1f ms after the stage began (2 cycles = 24 ms)\n",
              "sensor x stall (watchdog, realtime)", res.watchdog_detect_ms);
}

TEST(FaultMatrixDeathTest, AStageThatNeverReturnsEndsTheProcessAfterStop) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        run("watchdog_exit", {sensor_fault("stall", 1, ", busy_ms: 5000"), {"cycle.watchdog_ms", "20"}});
        std::exit(0);
      },
      ::testing::ExitedWithCode(1), "");
}

// --- robot state and shutdown ------------------------------------------------------------------

namespace {
std::atomic<bool> g_stop{false};
void stop_at_60(std::uint64_t tick, void*) {
  if (tick == 60) g_stop = true;
}
}  // namespace

TEST(FaultMatrix, InterruptSendsZeroAndStopsAndFlushesEveryRow) {
  core::Runtime rt(core::load_config(kBase), loader());
  core::RunOptions opt;
  opt.out_dir = std::filesystem::path(MINT_BINARY_DIR) / "test-output" / "faults" / "interrupt";
  opt.quiet = true;
  g_stop = false;
  opt.stop_flag = &g_stop;
  opt.tick_hook = stop_at_60;
  const auto res = rt.run(opt);
  EXPECT_EQ(res.stop_reason, "interrupted");
  EXPECT_EQ(res.cycles, 60u);
  EXPECT_EQ(res.rows_written, 60u);
  EXPECT_EQ(read_csv(res.csv).rows.size(), 60u);
}

TEST(FaultMatrix, ARunKilledWithSigkillLeavesAReadableCsv) {
  // A child process runs on the real clock; once run.csv has rows, it is killed with SIGKILL.
  // The recorder writes whole rows and flushes at least every 100 ms: every line but possibly
  // the last is a complete row.
  const auto dir = std::filesystem::path(MINT_BINARY_DIR) / "test-output" / "faults" / "sigkill";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    core::Runtime rt(core::load_config(kBase, {{"cycle.clock", "realtime"}}), loader());
    core::RunOptions opt;
    opt.out_dir = dir;
    opt.quiet = true;
    opt.stop_after.cycles = 2000;  // 24 s: far longer than the test waits
    rt.run(opt);
    std::_Exit(0);
  }
  const auto csv = dir / "run.csv";
  auto lines = [&] {
    std::ifstream in(csv);
    std::size_t n = 0;
    std::string l;
    while (std::getline(in, l)) ++n;
    return n;
  };
  for (int i = 0; i < 200 && lines() < 20; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  const auto columns = static_cast<std::size_t>(std::count(header.begin(), header.end(), ',')) + 1;
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_GE(rows.size(), 19u);
  double last_time = -1;
  for (std::size_t r = 0; r + 1 < rows.size(); ++r) {
    EXPECT_EQ(static_cast<std::size_t>(std::count(rows[r].begin(), rows[r].end(), ',')) + 1, columns) << r;
    const double t = std::stod(rows[r].substr(0, rows[r].find(',')));
    EXPECT_GT(t, last_time) << r;
    last_time = t;
  }
}

// --- robot interface faults (sim_kuka's `faults:`) ----------------------------------------------

class RobotFaults : public ::testing::TestWithParam<const char*> {};

TEST_P(RobotFaults, NoCommandFromAStateThatCouldNotBeRead) {
  const std::string kind = GetParam();
  const RunOutput r = run("robot_" + kind, {{"robot.params.faults", "[{kind: " + kind + ", at_s: " + seconds(kOnset) +
                                                                        ", for_s: " + seconds(kLength) + "}]"}});
  const Table& t = r.table;
  const Observed o = observe(t, "core.fault");
  report("robot x " + kind, o);
  ASSERT_TRUE(o.detected);
  EXPECT_EQ(*o.detected, kOnset);
  for (std::uint64_t k = kOnset; k < kOnset + kLength; ++k) {
    EXPECT_EQ(t.at(k, "core.fault"), static_cast<double>(core::CoreFault::robot_invalid)) << k;
    EXPECT_EQ(t.at(k, "core.robot_valid"), 0.0) << k;
    EXPECT_EQ(t.cmd_abs(k), 0.0) << k;
  }
  // The module holds while the state is invalid (its own fault stays clear) and corrects again
  // as soon as the state is back.
  ASSERT_TRUE(o.recovered);
  EXPECT_EQ(*o.recovered, kOnset + kLength);
  EXPECT_GT(t.cmd_abs(kOnset + kLength + 1), 0.0);
  EXPECT_EQ(r.result.robot_errors, kind == "invalid_state" ? 0u : kLength);
}

INSTANTIATE_TEST_SUITE_P(Matrix, RobotFaults, ::testing::Values("invalid_state", "error", "throw"));
