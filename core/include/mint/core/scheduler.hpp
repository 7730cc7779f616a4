#pragma once
// Periodic release of the cycle on absolute deadlines: tick k is due at start + k * period
// (tick 0 at start). When a tick is found to be late at its wait (the previous cycle overran),
// the deadlines that have already passed are counted as missed and skipped; the scheduler waits
// for the next deadline still in the future, so it never bursts to catch up and stays aligned
// to the original grid.
#include <mint/core/clock.hpp>

#include <cstdint>

namespace mint::core {

struct TickTiming {
  std::uint64_t tick = 0;           // index on the deadline grid (skipped ticks leave gaps)
  sdk::TimeNs deadline_ns = 0;      // start + tick * period
  sdk::TimeNs woke_ns = 0;          // clock time when the wait returned
  sdk::TimeNs lateness_ns = 0;      // woke - deadline (wake-up latency)
  std::uint64_t missed_cycles = 0;  // deadlines skipped just before this tick
};

class PeriodicScheduler {
 public:
  // Throws std::invalid_argument unless period_ns > 0.
  PeriodicScheduler(Clock& clock, sdk::TimeNs period_ns);

  // Sets the grid origin to now. wait_next() calls it when it has not been called.
  void start() noexcept;
  // Sleeps until the next due tick and says how it went.
  TickTiming wait_next() noexcept;

  std::uint64_t overruns() const noexcept { return overruns_; }            // waits that skipped
  std::uint64_t missed_cycles() const noexcept { return missed_cycles_; }  // deadlines skipped
  sdk::TimeNs period_ns() const noexcept { return period_ns_; }
  sdk::TimeNs start_ns() const noexcept { return start_ns_; }

 private:
  Clock& clock_;
  sdk::TimeNs period_ns_;
  sdk::TimeNs start_ns_ = 0;
  std::uint64_t next_tick_ = 0;
  std::uint64_t overruns_ = 0;
  std::uint64_t missed_cycles_ = 0;
  bool started_ = false;
};

}  // namespace mint::core
