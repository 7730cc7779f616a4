// `mint rt-check`'s measurement and verdict (rt_check.hpp); the system checks are in
// rt_system.cpp.
#include <mint/core/rt_check.hpp>
#include <mint/core/scheduler.hpp>

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace mint::core {

RtRecorder::RtRecorder(std::size_t capacity) : wake_(capacity), end_(capacity) {}

void RtRecorder::add(std::int64_t wake_ns, std::int64_t end_ns, std::uint64_t missed_before) noexcept {
  const double wake_us = static_cast<double>(wake_ns) * 1e-3;
  wake_.add(wake_us);
  end_.add(static_cast<double>(end_ns) * 1e-3);
  const auto bin = std::upper_bound(kRtHistogramBoundsUs.begin(), kRtHistogramBoundsUs.end(), wake_us);
  ++histogram_[static_cast<std::size_t>(bin - kRtHistogramBoundsUs.begin())];
  ++cycles_;
  missed_ += missed_before;
  if (raw_.size() < raw_.capacity()) raw_.emplace_back(wake_ns, end_ns);  // within the reserve
}

void RtRecorder::keep_raw(std::size_t n) { raw_.reserve(n); }

RtFigures RtRecorder::figures(std::int64_t period_ns, std::uint64_t overruns) const {
  RtFigures f;
  f.period_ns = period_ns;
  f.cycles = cycles_;
  f.missed_cycles = missed_;
  f.overruns = overruns;
  f.wake_us = wake_.summary();
  f.end_us = end_.summary();
  f.histogram = histogram_;
  return f;
}

namespace {
// The synthetic load: spin on the clock for `work_ns`, writing a buffer so that the cycle also
// touches memory (a cold cache and TLB after the sleep are part of what a real cycle pays).
void spin_load(Clock& clock, std::int64_t until_ns, std::array<std::uint64_t, 512>& scratch) noexcept {
  std::uint64_t x = 0x9e3779b97f4a7c15ULL;
  std::size_t i = 0;
  while (clock.now_ns() < until_ns) {
    for (int k = 0; k < 64; ++k, ++i) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      scratch[i % scratch.size()] += x;
    }
  }
}
}  // namespace

std::uint64_t measure_cycles(Clock& clock, std::int64_t period_ns, std::int64_t work_ns, std::uint64_t cycles,
                             const std::atomic<bool>* stop, RtRecorder& out) {
  PeriodicScheduler scheduler(clock, period_ns);
  std::array<std::uint64_t, 512> scratch{};
  // One cycle unrecorded: tick 0 is due at start(), so its wait always finds it a little late
  // and skips it; from the next tick on the grid is where the wait begins before the deadline.
  scheduler.start();
  scheduler.wait_next();
  const std::uint64_t overruns_before = scheduler.overruns();
  for (std::uint64_t n = 0; n < cycles; ++n) {
    if (stop && stop->load(std::memory_order_relaxed)) break;
    const TickTiming t = scheduler.wait_next();
    if (work_ns > 0) spin_load(clock, t.woke_ns + work_ns, scratch);
    out.add(t.lateness_ns, clock.now_ns() - t.deadline_ns, t.missed_cycles);
  }
  return scheduler.overruns() - overruns_before;
}

const char* to_string(RtLevel level) noexcept {
  switch (level) {
    case RtLevel::holds: return "holds";
    case RtLevel::marginal: return "marginal";
    case RtLevel::does_not_hold: return "does not hold";
  }
  return "unknown";
}

namespace {
std::string ms(std::int64_t ns) { return fmt::format("{:g} ms", static_cast<double>(ns) * 1e-6); }
std::string us(double v) { return fmt::format("{:.0f} us", v); }

// The rules that make a period impossible; empty when none applies.
std::string does_not_hold_reason(const RtJudgeInput& in, double period_us) {
  const RtFigures& f = in.figures;
  if (f.cycles == 0 || f.end_us.count == 0) return "nothing was measured";
  const bool same_period = in.period_ns == f.period_ns;
  if (same_period && f.missed_cycles > 0)
    return fmt::format(
        "{} of {} cycles were missed (a cycle ended after the next deadline); the slowest ended {} "
        "after its deadline",
        f.missed_cycles, f.cycles + f.missed_cycles, us(f.end_us.max));
  if (f.end_us.max > period_us)
    return fmt::format(
        "the slowest cycle ended {} after its deadline, more than the {} period: its answer would "
        "have been late{}",
        us(f.end_us.max), ms(in.period_ns),
        same_period ? "" : fmt::format(" (latencies measured at {})", ms(f.period_ns)));
  return {};
}
}  // namespace

RtVerdict judge_rt(const RtJudgeInput& in) {
  const RtFigures& f = in.figures;
  RtVerdict v;
  v.period_ns = in.period_ns;
  const double period_us = static_cast<double>(in.period_ns) * 1e-3;
  if (std::string r = does_not_hold_reason(in, period_us); !r.empty()) {
    v.level = RtLevel::does_not_hold;
    v.reason = std::move(r);
    return v;
  }
  const std::string figures = fmt::format(
      "cycle end p99.9 {}, max {} after the deadline ({:.0f} % of {}), wake-up p99 {}, {} cycles", us(f.end_us.p999),
      us(f.end_us.max), 100.0 * f.end_us.max / period_us, ms(in.period_ns), us(f.wake_us.p99), f.cycles);
  v.level = RtLevel::marginal;
  if (f.end_us.max > period_us / 2) v.reason = "the slowest cycle used more than half of the period: " + figures;
  else if (f.end_us.p999 > period_us / 4)
    v.reason = "one cycle in a thousand used more than a quarter of the period: " + figures;
  else if (f.cycles < kRtMinCyclesForHolds)
    v.reason = fmt::format(
        "no cycle came near the deadline, but {} cycles are too few to show the rare long "
        "wake-ups (run at least {}, e.g. --duration {:.0f}s): {}",
        f.cycles, kRtMinCyclesForHolds,
        std::ceil(static_cast<double>(kRtMinCyclesForHolds) * static_cast<double>(f.period_ns) * 1e-9 - 1e-6), figures);
  else if (!in.realtime_applied)
    v.reason =
        "no cycle came near the deadline, but without the real-time priority; measure as the service runs "
        "(root, or LimitRTPRIO): " +
        figures;
  else {
    v.level = RtLevel::holds;
    v.reason = "no cycle came near the deadline: " + figures;
  }
  return v;
}

}  // namespace mint::core
