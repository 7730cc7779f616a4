#include <mint/core/scheduler.hpp>

#include <stdexcept>
#include <string>

namespace mint::core {

PeriodicScheduler::PeriodicScheduler(Clock& clock, sdk::TimeNs period_ns) : clock_(clock), period_ns_(period_ns) {
  if (period_ns <= 0)
    throw std::invalid_argument("scheduler period must be positive, got " + std::to_string(period_ns) + " ns");
}

void PeriodicScheduler::start() noexcept {
  start_ns_ = clock_.now_ns();
  next_tick_ = 0;
  overruns_ = 0;
  missed_cycles_ = 0;
  started_ = true;
}

TickTiming PeriodicScheduler::wait_next() noexcept {
  if (!started_) start();
  TickTiming t;
  t.tick = next_tick_;
  t.deadline_ns = start_ns_ + static_cast<sdk::TimeNs>(t.tick) * period_ns_;
  const sdk::TimeNs now = clock_.now_ns();
  // Tick 0 is due at start(): reaching it a few microseconds later is the start, not an overrun.
  if (now > t.deadline_ns && t.tick > 0) {
    // Late: every deadline up to and including `now` has passed; go to the first one after it.
    const auto skipped = static_cast<std::uint64_t>((now - t.deadline_ns + period_ns_ - 1) / period_ns_);
    t.missed_cycles = skipped;
    t.tick += skipped;
    t.deadline_ns += static_cast<sdk::TimeNs>(skipped) * period_ns_;
    ++overruns_;
    missed_cycles_ += skipped;
  }
  clock_.sleep_until(t.deadline_ns);
  t.woke_ns = clock_.now_ns();
  t.lateness_ns = t.woke_ns - t.deadline_ns;
  next_tick_ = t.tick + 1;
  return t;
}

}  // namespace mint::core
