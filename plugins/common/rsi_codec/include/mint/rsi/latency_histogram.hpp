#pragma once
// A fixed-bin histogram of durations: storage allocated once in the constructor, record() is a
// few instructions and never allocates, percentiles are read off the bins after the run.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mint::rsi {

class LatencyHistogram {
 public:
  // Bins of `bin_ns` up to `range_ns`; longer durations go to an overflow count (max is exact).
  explicit LatencyHistogram(std::int64_t bin_ns = 250, std::int64_t range_ns = 25'000'000)
      : bin_ns_(bin_ns), bins_(static_cast<std::size_t>(range_ns / bin_ns), 0) {}

  void record(std::int64_t ns) noexcept {
    if (ns < 0) ns = 0;
    ++count_;
    max_ns_ = std::max(max_ns_, ns);
    const auto bin = static_cast<std::size_t>(ns / bin_ns_);
    if (bin < bins_.size()) ++bins_[bin];
    else ++overflow_;
  }

  std::uint64_t count() const noexcept { return count_; }
  std::uint64_t overflow() const noexcept { return overflow_; }
  std::int64_t max_ns() const noexcept { return max_ns_; }

  // The upper edge of the bin holding the q-quantile (q in [0, 1]); the exact max when that
  // sample overflowed; NaN when empty.
  double quantile_ns(double q) const noexcept {
    if (count_ == 0) return std::nan("");
    const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < bins_.size(); ++i) {
      seen += bins_[i];
      if (seen >= std::max<std::uint64_t>(rank, 1))
        return std::min(static_cast<double>((i + 1) * static_cast<std::size_t>(bin_ns_)), static_cast<double>(max_ns_));
    }
    return static_cast<double>(max_ns_);
  }

 private:
  std::int64_t bin_ns_;
  std::vector<std::uint32_t> bins_;
  std::uint64_t count_ = 0;
  std::uint64_t overflow_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace mint::rsi
