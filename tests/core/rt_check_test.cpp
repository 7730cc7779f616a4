// mint rt-check's library part: the figures of a measurement (on a FakeClock), the verdict on
// recorded latency samples (holds / marginal / does not hold), and the system checks on a fake
// /proc and /sys tree.
#include <mint/core/rt_check.hpp>

#include <mint/alloc_counter.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace mint::core;

namespace {

constexpr std::int64_t k12ms = 12'000'000;
constexpr std::int64_t k4ms = 4'000'000;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Figures from recorded (wake-up, cycle end) samples in µs, as measure_cycles() would record them.
RtFigures figures_from(const std::vector<std::pair<double, double>>& samples_us, std::uint64_t missed = 0,
                       std::int64_t period_ns = k12ms) {
  RtRecorder r(samples_us.size() + 1);
  for (std::size_t i = 0; i < samples_us.size(); ++i)
    r.add(static_cast<std::int64_t>(samples_us[i].first * 1e3), static_cast<std::int64_t>(samples_us[i].second * 1e3),
          i == 0 ? missed : 0);
  return r.figures(period_ns, missed > 0 ? 1 : 0);
}

// n cycles: wake-up `wake_us`, cycle end `end_us`, with `spikes` cycles of `spike_end_us` spread among them.
std::vector<std::pair<double, double>> samples(std::size_t n, double wake_us, double end_us, std::size_t spikes = 0,
                                               double spike_end_us = 0) {
  std::vector<std::pair<double, double>> s(n, {wake_us, end_us});
  for (std::size_t k = 0; k < spikes; ++k) s[(k * 7919) % n] = {spike_end_us - (end_us - wake_us), spike_end_us};
  return s;
}

RtVerdict judge(const RtFigures& f, std::int64_t period, bool rt = true) { return judge_rt({f, period, rt}); }

// A clock that moves 1 µs each time it is read (so a load that spins on it ends) and jumps to a
// deadline when slept on.
class TickingClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override { return t_ += 1'000; }
  void sleep_until(std::int64_t t) noexcept override {
    if (t > t_) t_ = t;
  }

 private:
  std::int64_t t_ = 0;
};

}  // namespace

TEST(RtRecorder, CountsPercentilesMissedCyclesAndHistogram) {
  RtRecorder r(100);
  for (int i = 1; i <= 100; ++i) r.add(i * 1000, i * 1000 + 100'000, i == 50 ? 2 : 0);  // 1..100 µs
  const RtFigures f = r.figures(k12ms, 1);
  EXPECT_EQ(f.cycles, 100u);
  EXPECT_EQ(f.missed_cycles, 2u);
  EXPECT_EQ(f.overruns, 1u);
  EXPECT_DOUBLE_EQ(f.wake_us.p50, 50.0);
  EXPECT_DOUBLE_EQ(f.wake_us.p99, 99.0);
  EXPECT_DOUBLE_EQ(f.wake_us.max, 100.0);
  EXPECT_DOUBLE_EQ(f.end_us.max, 200.0);
  // Bins: < 10 us: 1..9; < 20: 10..19; < 50: 20..49; < 100: 50..99; < 200: 100.
  EXPECT_EQ(f.histogram[0], 9u);
  EXPECT_EQ(f.histogram[1], 10u);
  EXPECT_EQ(f.histogram[2], 30u);
  EXPECT_EQ(f.histogram[3], 50u);
  EXPECT_EQ(f.histogram[4], 1u);
  std::uint64_t total = 0;
  for (auto c : f.histogram) total += c;
  EXPECT_EQ(total, 100u);
}

TEST(RtRecorder, AddDoesNotAllocate) {
  RtRecorder r(1000);
  mint::testing::AllocScope scope;
  for (int i = 0; i < 1000; ++i) r.add(i * 10, i * 20, 0);
  EXPECT_EQ(scope.count(), 0u);
}

TEST(MeasureCycles, EachCycleWakesAtItsDeadlineAndEndsAfterItsLoad) {
  TickingClock clock;
  RtRecorder r(64);
  const auto overruns = measure_cycles(clock, k4ms, 150'000, 50, nullptr, r);
  const RtFigures f = r.figures(k4ms, overruns);
  EXPECT_EQ(f.cycles, 50u);
  EXPECT_EQ(overruns, 0u);
  EXPECT_EQ(f.missed_cycles, 0u);
  EXPECT_DOUBLE_EQ(f.wake_us.max, 1.0);   // one reading of the clock after the deadline
  EXPECT_DOUBLE_EQ(f.end_us.min, 152.0);  // the load spins until 150 µs after the wake-up
  EXPECT_DOUBLE_EQ(f.end_us.max, 152.0);
}

TEST(MeasureCycles, ALoadLongerThanThePeriodMissesCycles) {
  TickingClock clock;
  RtRecorder r(16);
  const auto overruns = measure_cycles(clock, k4ms, 5'000'000, 10, nullptr, r);  // 5 ms of load at 4 ms
  const RtFigures f = r.figures(k4ms, overruns);
  EXPECT_EQ(f.cycles, 10u);
  EXPECT_EQ(overruns, 9u);  // every wait but the first finds its deadline passed
  EXPECT_EQ(f.missed_cycles, 9u);
  EXPECT_EQ(judge(f, k4ms).level, RtLevel::does_not_hold);
}

TEST(MeasureCycles, StopsBetweenCyclesWhenTheFlagIsSet) {
  TickingClock clock;
  RtRecorder r(16);
  std::atomic<bool> stop{true};
  measure_cycles(clock, k4ms, 0, 10, &stop, r);
  EXPECT_EQ(r.figures(k4ms, 0).cycles, 0u);
}

TEST(RtVerdict, HoldsWhenNoCycleComesNearTheDeadline) {
  // 6000 cycles: wake-up 60 µs, end 160 µs, ten spikes ending 900 µs after the deadline.
  const RtFigures f = figures_from(samples(6000, 60, 160, 10, 900));
  const RtVerdict v = judge(f, k12ms);
  EXPECT_EQ(v.level, RtLevel::holds) << v.reason;
  EXPECT_TRUE(contains(v.reason, "max 900 us")) << v.reason;
  EXPECT_TRUE(contains(v.reason, "6000 cycles")) << v.reason;
  // The same samples for 4 ms: the 900 µs max is 22 % of it, under a quarter: still holds.
  EXPECT_EQ(judge(f, k4ms).level, RtLevel::holds) << judge(f, k4ms).reason;
}

TEST(RtVerdict, MarginalWhenTheSlowestCycleUsesMoreThanHalfThePeriod) {
  const RtFigures f = figures_from(samples(6000, 60, 160, 1, 2500));  // 2.5 ms of 4 ms
  const RtVerdict v = judge(f, k4ms);
  EXPECT_EQ(v.level, RtLevel::marginal);
  EXPECT_TRUE(contains(v.reason, "more than half")) << v.reason;
  EXPECT_EQ(judge(f, k12ms).level, RtLevel::holds);  // 21 % of 12 ms
}

TEST(RtVerdict, MarginalWhenOneCycleInAThousandUsesAQuarterOfThePeriod) {
  const RtFigures f = figures_from(samples(6000, 60, 160, 12, 1500));  // 0.2 % of cycles end at 1.5 ms
  const RtVerdict v = judge(f, k4ms);
  EXPECT_EQ(v.level, RtLevel::marginal);
  EXPECT_TRUE(contains(v.reason, "one cycle in a thousand")) << v.reason;
}

TEST(RtVerdict, MarginalWhenTooFewCyclesOrNoRealtimePriority) {
  const RtFigures short_run = figures_from(samples(400, 60, 160));  // 5 s at 12 ms
  const RtVerdict a = judge(short_run, k12ms);
  EXPECT_EQ(a.level, RtLevel::marginal);
  EXPECT_TRUE(contains(a.reason, "too few")) << a.reason;
  EXPECT_TRUE(contains(a.reason, "--duration 60s")) << a.reason;
  const RtVerdict b = judge(figures_from(samples(6000, 60, 160)), k12ms, /*rt=*/false);
  EXPECT_EQ(b.level, RtLevel::marginal);
  EXPECT_TRUE(contains(b.reason, "without the real-time priority")) << b.reason;
}

TEST(RtVerdict, DoesNotHoldWithAMissedCycleOrACycleEndingAfterThePeriod) {
  const RtFigures missed = figures_from(samples(6000, 60, 160, 1, 13000), 1);
  const RtVerdict a = judge(missed, k12ms);
  EXPECT_EQ(a.level, RtLevel::does_not_hold);
  EXPECT_TRUE(contains(a.reason, "1 of 6001 cycles were missed")) << a.reason;
  // 5 ms wake-ups at 12 ms: nothing missed there, but a 4 ms answer would have been late.
  const RtFigures late = figures_from(samples(6000, 60, 160, 3, 5000));
  EXPECT_EQ(judge(late, k12ms).level, RtLevel::holds);
  const RtVerdict b = judge(late, k4ms);
  EXPECT_EQ(b.level, RtLevel::does_not_hold);
  EXPECT_TRUE(contains(b.reason, "5000 us after its deadline, more than the 4 ms period")) << b.reason;
  EXPECT_TRUE(contains(b.reason, "measured at 12 ms")) << b.reason;
  EXPECT_EQ(judge(RtFigures{}, k12ms).level, RtLevel::does_not_hold);
}

// Samples recorded on the shared VM of docs/performance.md: `mint rt-check --duration 60s
// --priority 80` (SCHED_FIFO 80, mlockall, 100 µs load), wake-up and cycle end per cycle.
TEST(RtVerdict, TheRecordedVmSamplesDoNotHold4msAndAreMarginalOrWorseAt12ms) {
  std::ifstream in(std::string(MINT_SOURCE_DIR) + "/tests/core/data/rt_check_vm_fifo80.txt");
  ASSERT_TRUE(in) << "missing recorded samples";
  std::vector<std::pair<double, double>> s;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    double w = 0, e = 0;
    if (std::sscanf(line.c_str(), "%lf %lf", &w, &e) == 2) s.emplace_back(w, e);
  }
  ASSERT_GT(s.size(), 4000u);
  const RtFigures f = figures_from(s);
  EXPECT_NE(judge(f, k12ms).level, RtLevel::holds) << judge(f, k12ms).reason;
  EXPECT_EQ(judge(f, k4ms).level, RtLevel::does_not_hold) << judge(f, k4ms).reason;
}

// --- System checks on a fake tree.
namespace {
struct FakeRoot {
  fs::path root = fs::temp_directory_path() / ("mint_rt_root_" + std::to_string(::getpid()));
  FakeRoot() { fs::remove_all(root); }
  ~FakeRoot() { fs::remove_all(root); }
  void write(const std::string& rel, const std::string& text) const {
    fs::create_directories((root / rel).parent_path());
    std::ofstream(root / rel) << text << "\n";
  }
  void rt_thread(int pid, const std::string& comm, int policy, int prio, const std::string& cpus, int ppid) const {
    const std::string dir = "proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/";
    // pid (comm) state, then fields 4..41: 37 zeros up to rt_priority (40) and policy (41).
    std::string stat = std::to_string(pid) + " (" + comm + ") S";
    for (int field = 4; field <= 39; ++field) stat += " 0";
    stat += " " + std::to_string(prio) + " " + std::to_string(policy) + " 0 0 0";
    write(dir + "stat", stat);
    write(dir + "comm", comm);
    write(dir + "status", "Name:\t" + comm + "\nPPid:\t" + std::to_string(ppid) + "\nCpus_allowed_list:\t" + cpus);
  }
};

const SystemCheck& find(const std::vector<SystemCheck>& checks, const std::string& name) {
  for (const auto& c : checks)
    if (c.name == name) return c;
  static const SystemCheck none{"(missing)", CheckStatus::bad, "", ""};
  return none;
}
}  // namespace

TEST(RtSystem, ParsesCpuLists) {
  EXPECT_EQ(parse_cpu_list("0-3,8,10-11\n"), (std::set<int>{0, 1, 2, 3, 8, 10, 11}));
  EXPECT_TRUE(parse_cpu_list("").empty());
  EXPECT_EQ(parse_cpu_list("2"), (std::set<int>{2}));
}

TEST(RtSystem, AWellPreparedCellPcPassesEveryCheck) {
  FakeRoot t;
  t.write("proc/sys/kernel/osrelease", "6.1.0-13-rt-amd64");
  t.write("proc/sys/kernel/version", "#1 SMP PREEMPT_RT Debian 6.1.55-1");
  t.write("sys/kernel/realtime", "1");
  t.write("sys/devices/system/cpu/isolated", "2-3");
  t.write("sys/devices/system/cpu/nohz_full", "2-3");
  t.write("sys/devices/system/cpu/cpu3/cpufreq/scaling_governor", "performance");
  t.write("sys/devices/system/cpu/smt/active", "0");
  t.write("proc/sys/kernel/sched_rt_runtime_us", "950000");
  t.write("proc/sys/kernel/sched_rt_period_us", "1000000");
  t.write("proc/self/limits",
          "Max locked memory         unlimited            unlimited            bytes\n"
          "Max realtime priority     99                   99");
  t.write("proc/self/status", "Name:\tmint\nCapEff:\t0000000000000000");
  t.write("proc/cpuinfo", "flags\t\t: fpu vme sse2");
  t.rt_thread(10, "migration/3", 1, 99, "3", 2);  // a kernel per-CPU thread: expected
  t.rt_thread(500, "other_rt", 1, 90, "0-1", 1);  // a user RT thread elsewhere
  const auto checks = check_system(probe_system(t.root, 3), {80, 3, true});
  for (const auto& c : checks) EXPECT_EQ(c.status, CheckStatus::ok) << c.name << ": " << c.value << " " << c.advice;
  EXPECT_EQ(checks.size(), 10u);
  EXPECT_TRUE(contains(find(checks, "rt threads").value, "1 kernel threads")) << find(checks, "rt threads").value;
}

TEST(RtSystem, AnUnpreparedPcGetsAdviceForEachProblem) {
  FakeRoot t;
  t.write("proc/sys/kernel/osrelease", "6.1.0-13-amd64");
  t.write("proc/sys/kernel/version", "#1 SMP PREEMPT_DYNAMIC Debian 6.1.55-1");
  t.write("sys/devices/system/cpu/isolated", "");
  t.write("sys/devices/system/cpu/cpu1/cpufreq/scaling_governor", "powersave");
  t.write("sys/devices/system/cpu/smt/active", "1");
  t.write("sys/devices/system/cpu/cpu1/topology/thread_siblings_list", "1,5");
  t.write("proc/sys/kernel/sched_rt_runtime_us", "500000");
  t.write("proc/self/limits",
          "Max locked memory         8388608              8388608              bytes\n"
          "Max realtime priority     0                    0");
  t.write("proc/self/status", "CapEff:\t0000000000000000");
  t.write("proc/cpuinfo", "flags\t\t: fpu sse2 hypervisor");
  t.rt_thread(700, "plc_task", 2, 85, "0-7", 1);  // may run on CPU 1
  const auto checks = check_system(probe_system(t.root, 1), {80, 1, true});
  EXPECT_EQ(find(checks, "kernel").status, CheckStatus::warn);
  EXPECT_TRUE(contains(find(checks, "kernel").advice, "linux-image-rt-amd64"));
  EXPECT_TRUE(contains(find(checks, "isolcpus").advice, "isolcpus=1"));
  EXPECT_TRUE(contains(find(checks, "nohz_full").advice, "nohz_full=1 rcu_nocbs=1"));
  EXPECT_TRUE(contains(find(checks, "cpufreq").value, "powersave"));
  EXPECT_TRUE(contains(find(checks, "SMT").value, "CPUs 1,5"));
  EXPECT_EQ(find(checks, "machine").status, CheckStatus::warn);
  EXPECT_EQ(find(checks, "rt throttling").status, CheckStatus::warn);
  EXPECT_TRUE(contains(find(checks, "memlock").value, "8388608"));
  EXPECT_EQ(find(checks, "rtprio").status, CheckStatus::bad);
  EXPECT_TRUE(contains(find(checks, "rtprio").advice, "LimitRTPRIO"));
  EXPECT_TRUE(contains(find(checks, "rt threads").value, "plc_task (pid 700, RR 85)"))
      << find(checks, "rt threads").value;
}

TEST(RtSystem, CapabilitiesStandInForLimitsAndAnUnpinnedCycleIsSaid) {
  FakeRoot t;
  t.write("proc/self/limits",
          "Max locked memory         65536                65536                bytes\n"
          "Max realtime priority     0                    0");
  t.write("proc/self/status", "CapEff:\t000001ffffffffff");  // root: CAP_SYS_NICE and CAP_IPC_LOCK
  const auto checks = check_system(probe_system(t.root, -1), {80, -1, true});
  EXPECT_EQ(find(checks, "rtprio").status, CheckStatus::ok);
  EXPECT_EQ(find(checks, "memlock").status, CheckStatus::ok);
  EXPECT_TRUE(contains(find(checks, "isolcpus").value, "not pinned"));
  EXPECT_EQ(find(checks, "nohz_full").name, "(missing)");  // said once, under isolcpus
  EXPECT_EQ(find(checks, "cpufreq").status, CheckStatus::info);
}
