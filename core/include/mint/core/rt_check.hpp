#pragma once
// `mint rt-check`: can this PC hold the cycle? The measurement runs mint's own scheduler
// (PeriodicScheduler on the MonotonicClock, apply_realtime: the priority, CPU and memory lock a
// run would use) with a synthetic load in each cycle, and records, per cycle, the wake-up
// latency (deadline → wake-up) and the cycle end (deadline → end of the load). The verdict for a
// period is a pure function of those figures, so it is unit-tested on recorded samples; the
// system checks read /proc and /sys under a root folder, so they are tested on a fake tree.
#include <mint/core/clock.hpp>
#include <mint/core/stats.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace mint::core {

// --- Figures of a measurement ------------------------------------------------------------------

// Upper bounds (µs, exclusive) of the wake-up latency histogram's bins; the last bin has none.
inline constexpr std::array<double, 11> kRtHistogramBoundsUs{10, 20, 50, 100, 200, 500, 1000, 2000, 4000, 12000, 50000};
inline constexpr std::size_t kRtHistogramBins = kRtHistogramBoundsUs.size() + 1;

struct RtFigures {
  std::int64_t period_ns = 0;       // the period measured at
  std::uint64_t cycles = 0;         // cycles run
  std::uint64_t missed_cycles = 0;  // deadlines skipped because a cycle ended after the next one
  std::uint64_t overruns = 0;       // waits that found their deadline already passed
  LatencyStats::Summary wake_us;    // deadline → wake-up
  LatencyStats::Summary end_us;     // deadline → end of the cycle's load
  std::array<std::uint64_t, kRtHistogramBins> histogram{};  // of the wake-up latency
};

// Collects the per-cycle figures; add() does not allocate (call it on the measuring thread).
class RtRecorder {
 public:
  explicit RtRecorder(std::size_t capacity = 1 << 20);
  void add(std::int64_t wake_ns, std::int64_t end_ns, std::uint64_t missed_before) noexcept;
  // Figures so far (sorts copies: call after the measurement).
  RtFigures figures(std::int64_t period_ns, std::uint64_t overruns) const;
  // Keeps the first `n` (wake-up, cycle end) pairs in ns as well (reserved here; `--samples`).
  void keep_raw(std::size_t n);
  const std::vector<std::pair<std::int64_t, std::int64_t>>& raw() const noexcept { return raw_; }

 private:
  LatencyStats wake_, end_;
  std::vector<std::pair<std::int64_t, std::int64_t>> raw_;
  std::array<std::uint64_t, kRtHistogramBins> histogram_{};
  std::uint64_t cycles_ = 0, missed_ = 0;
};

// Runs `cycles` cycles of `period_ns` on `clock` with PeriodicScheduler; each cycle spins for
// `work_ns` on the clock (the synthetic load, writing a preallocated buffer) and is recorded.
// Returns early, between cycles, when `stop` is set. Returns the scheduler's overrun count.
// Settings (priority, CPU, memory lock) are the caller's: apply_realtime() before.
std::uint64_t measure_cycles(Clock& clock, std::int64_t period_ns, std::int64_t work_ns, std::uint64_t cycles,
                             const std::atomic<bool>* stop, RtRecorder& out);

// --- Verdict -----------------------------------------------------------------------------------

enum class RtLevel { holds, marginal, does_not_hold };
const char* to_string(RtLevel level) noexcept;  // "holds", "marginal", "does not hold"

struct RtVerdict {
  std::int64_t period_ns = 0;
  RtLevel level = RtLevel::does_not_hold;
  std::string reason;  // one sentence with the figures behind the level
};

struct RtJudgeInput {
  const RtFigures& figures;
  std::int64_t period_ns;         // the period to judge for (the measured one or another)
  bool realtime_applied = false;  // the measurement ran with the SCHED_FIFO priority it asked for
};

// Fewer cycles than this cannot show the rare long wake-ups: "holds" becomes "marginal".
inline constexpr std::uint64_t kRtMinCyclesForHolds = 5000;

// The rules (docs/deployment.md "What rt-check's verdict means"), with E = deadline → cycle end:
//  - does not hold: nothing measured; a missed cycle (at the measured period); E max > period
//    (that cycle's answer would have been late).
//  - marginal: E max > period / 2 or E p99.9 > period / 4 (little headroom left for the real
//    cycle's variation); fewer than kRtMinCyclesForHolds cycles; measured without the
//    real-time priority (not the conditions of the service).
//  - holds: otherwise.
RtVerdict judge_rt(const RtJudgeInput& in);

// --- The system --------------------------------------------------------------------------------

enum class CheckStatus { ok, warn, bad, info };
const char* to_string(CheckStatus s) noexcept;  // "ok", "warn", "bad", "info"

struct SystemCheck {
  std::string name;  // "kernel", "isolcpus", ...
  CheckStatus status = CheckStatus::info;
  std::string value;   // what was found
  std::string advice;  // what to change (empty when nothing)
};

struct RtThread {
  int pid = 0, tid = 0;
  std::string comm;
  int policy = 0;       // SCHED_FIFO = 1, SCHED_RR = 2
  int priority = 0;     // rt_priority
  bool kernel = false;  // a kernel thread (no memory map: parent kthreadd)
  std::set<int> cpus;   // where it may run (Cpus_allowed_list)
};

// What rt-check reads of the system; every field is the file's text (trimmed) or empty when the
// file does not exist.
struct SystemFacts {
  std::string kernel_release;        // /proc/sys/kernel/osrelease
  std::string kernel_version;        // /proc/sys/kernel/version ("#1 SMP PREEMPT_RT ...")
  std::string sys_realtime;          // /sys/kernel/realtime ("1" on PREEMPT_RT)
  std::string cmdline;               // /proc/cmdline
  std::string isolated;              // /sys/devices/system/cpu/isolated
  std::string nohz_full;             // /sys/devices/system/cpu/nohz_full
  std::string online;                // /sys/devices/system/cpu/online
  std::string governor;              // .../cpuN/cpufreq/scaling_governor of the chosen CPU (cpu0 if none)
  std::string smt_active;            // /sys/devices/system/cpu/smt/active
  std::string siblings;              // .../cpuN/topology/thread_siblings_list
  std::string rt_runtime_us;         // /proc/sys/kernel/sched_rt_runtime_us
  std::string rt_period_us;          // /proc/sys/kernel/sched_rt_period_us
  std::string limits;                // /proc/self/limits
  std::string cap_eff;               // CapEff of /proc/self/status (hex)
  bool hypervisor = false;           // "hypervisor" among /proc/cpuinfo's flags
  std::vector<RtThread> rt_threads;  // every SCHED_FIFO/RR thread of other processes
};

// Reads the facts under `root` ("/" on the real system; a fake tree in tests). `cpu` = -1: not
// pinned (the CPU-specific files of cpu0 are read).
SystemFacts probe_system(const std::filesystem::path& root, int cpu);

struct RtCheckSettings {
  int priority = 0;
  int cpu = -1;
  bool lock_memory = false;
};

// One check a line: PREEMPT_RT, isolcpus, nohz_full, cpufreq governor, SMT, RT throttling,
// memlock and rtprio limits, other real-time threads on the CPU, virtual machine.
std::vector<SystemCheck> check_system(const SystemFacts& facts, const RtCheckSettings& settings);

// "0-3,8,10-11" → {0, 1, 2, 3, 8, 10, 11}; what is not a number is skipped.
std::set<int> parse_cpu_list(const std::string& text);

}  // namespace mint::core
