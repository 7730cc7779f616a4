#pragma once
// Latency statistics for the cycle: count, min, mean and max over every value added, and
// percentiles by the nearest-rank method: the p-th percentile of n sorted values x(1..n) is
// x(ceil(p/100 * n)) (rank at least 1), always one of the values seen, never interpolated.
//
// add() never allocates: values go into a buffer reserved at construction. Beyond `capacity`
// values the buffer is a uniform reservoir sample (Vitter's algorithm R driven by a fixed-seed
// generator, so the same input gives the same summary): count/min/mean/max stay exact, the
// percentiles are then estimates from `capacity` samples.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mint::core {

class LatencyStats {
 public:
  explicit LatencyStats(std::size_t capacity = 1 << 20);  // throws std::invalid_argument if 0

  void add(double v) noexcept;  // NaN is ignored (not a measurement)

  struct Summary {
    std::uint64_t count = 0;                // values added (NaN excluded)
    double min, mean, p50, p99, p999, max;  // NaN when count == 0
    std::uint64_t sampled = 0;              // values the percentiles were computed from (min(count, capacity))
  };
  Summary summary() const;  // sorts a copy: call off the cycle
  void reset() noexcept;

  std::size_t capacity() const noexcept { return capacity_; }

  // The nearest-rank percentile of already sorted values; NaN when empty. `p_times_100`
  // is p * 100 (p50 -> 5000, p99.9 -> 9990), integer so that rank = ceil(p * n / 100) is exact.
  static double nearest_rank(const std::vector<double>& sorted, std::uint32_t p_times_100);

 private:
  std::uint64_t next_random() noexcept;

  std::size_t capacity_;
  std::vector<double> samples_;  // reserved to capacity_
  std::uint64_t count_ = 0;
  double sum_ = 0.0;
  double min_ = 0.0, max_ = 0.0;
  std::uint64_t rng_state_;
};

}  // namespace mint::core
