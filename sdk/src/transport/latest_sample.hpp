#pragma once
// The hand-off from a transport's I/O thread to the cycle: one writer publishes its newest value
// with the steady-clock time it was taken; any reader takes a consistent copy without a lock
// (a sequence lock: the writer makes the sequence odd while it writes, readers retry on a
// change). Every field is an atomic, so a reader racing the writer reads old or new values,
// never a torn double, and the retry makes the copy consistent. No allocation, no system call.
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/sources.hpp>
#include <mint/sdk/types.hpp>

#include <algorithm>

#include <atomic>
#include <cstdint>
#include <ctime>

namespace mint::sdk::transport {

// CLOCK_MONOTONIC in ns: the clock the I/O threads stamp with and read() ages against.
inline TimeNs steady_now_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

struct Sample {
  double value = kNaN;      // the signal (V, mA, counts) or the distance in mm
  TimeNs stamp_ns = 0;      // steady clock, when the value was taken
  std::uint64_t count = 0;  // values published so far (0: none yet)
};

class LatestSample {
 public:
  // Writer (the one I/O thread).
  void publish(double value, TimeNs stamp_ns) noexcept {
    // Odd while writing. The read-modify-write's acquire half keeps the stores below from moving
    // above it; each store's release makes a reader that sees it also see the odd sequence.
    // (No fences: ThreadSanitizer understands these orderings.)
    seq_.fetch_add(1, std::memory_order_acq_rel);
    value_.store(value, std::memory_order_release);
    stamp_.store(stamp_ns, std::memory_order_release);
    count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
    seq_.fetch_add(1, std::memory_order_release);
  }

  // Reader: false if the writer kept the value busy for every try (practically never: a write
  // is a few stores); `out` is then untouched.
  bool read(Sample& out) const noexcept {
    for (int attempt = 0; attempt < 64; ++attempt) {
      const std::uint64_t s1 = seq_.load(std::memory_order_acquire);
      if (s1 & 1u) continue;
      Sample s;  // acquire loads: the sequence is read again only after them
      s.value = value_.load(std::memory_order_acquire);
      s.stamp_ns = stamp_.load(std::memory_order_acquire);
      s.count = count_.load(std::memory_order_acquire);
      if (seq_.load(std::memory_order_relaxed) == s1) {
        out = s;
        return true;
      }
    }
    return false;
  }

 private:
  std::atomic<std::uint64_t> seq_{0};
  std::atomic<double> value_{kNaN};
  std::atomic<TimeNs> stamp_{0};
  std::atomic<std::uint64_t> count_{0};
};

// What the cycle makes of the newest sample at `now`: fresh, stale (older than max_age_ns) or
// nothing yet. Pure, for read() and its tests.
enum class Freshness : std::uint8_t { none, fresh, stale };

inline Freshness freshness(const Sample& s, TimeNs now_ns, TimeNs max_age_ns) noexcept {
  if (s.count == 0) return Freshness::none;
  return now_ns - s.stamp_ns > max_age_ns ? Freshness::stale : Freshness::fresh;
}

// The cycle's side of a transport, the same for every one: takes the newest sample, judges its
// age against max_age, fills the SourceReading (the value as `kind`: a wire signal or a measured
// distance) and counts what it saw. Only the cycle thread calls read(); report() is off the cycle.
class CycleHandOff {
 public:
  CycleHandOff(SourceKind kind, TimeNs max_age_ns) noexcept : kind_(kind), max_age_ns_(max_age_ns) {}

  Result read(const LatestSample& latest, SourceReading& out) noexcept {
    out.kind = kind_;
    out.is_model_input = false;
    out.distance_mm = kNaN;
    out.signal = kNaN;
    out.stale = false;
    out.age_ns = 0;
    Sample s;
    if (!latest.read(s)) {
      ++busy_reads_;
      return Result::no_data;
    }
    const TimeNs now = steady_now_ns();
    switch (freshness(s, now, max_age_ns_)) {
      case Freshness::none: ++empty_reads_; return Result::no_data;
      case Freshness::stale:
        ++stale_reads_;
        out.stale = true;
        out.age_ns = now - s.stamp_ns;
        return Result::timeout;
      case Freshness::fresh: break;
    }
    // NaN from a measured distance: the device said "no object"
    (kind_ == SourceKind::signal ? out.signal : out.distance_mm) = s.value;
    out.age_ns = now - s.stamp_ns;
    max_fresh_age_ns_ = std::max(max_fresh_age_ns_, out.age_ns);
    ++fresh_reads_;
    return Result::ok;
  }

  void report(ReportSink& sink) const {
    sink.number("source_fresh_reads", static_cast<double>(fresh_reads_));
    sink.number("source_stale_reads", static_cast<double>(stale_reads_));
    sink.number("source_empty_reads", static_cast<double>(empty_reads_));
    sink.number("source_busy_reads", static_cast<double>(busy_reads_));
    sink.number("source_max_fresh_age_ms", static_cast<double>(max_fresh_age_ns_) * 1e-6);
  }

 private:
  SourceKind kind_;
  TimeNs max_age_ns_;
  std::uint64_t fresh_reads_ = 0, stale_reads_ = 0, empty_reads_ = 0, busy_reads_ = 0;
  TimeNs max_fresh_age_ns_ = 0;
};

}  // namespace mint::sdk::transport
