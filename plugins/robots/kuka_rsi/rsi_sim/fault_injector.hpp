#pragma once
// Seeded fault decisions for the controller simulator, so a faulty run repeats exactly.
#include "sim_options.hpp"

#include <random>
#include <string_view>

namespace mint::rsi_sim {

class FaultInjector {
 public:
  FaultInjector(const FaultOptions& faults, std::uint64_t seed) : f_(faults), rng_(seed) {}

  bool drop() { return chance(f_.drop_percent); }
  bool drop_reply() { return chance(f_.drop_reply_percent); }
  bool duplicate() { return chance(f_.duplicate_percent); }
  bool reorder() { return chance(f_.reorder_percent); }
  bool delay() { return chance(f_.delay_percent); }
  bool garbage() { return chance(f_.garbage_percent); }
  bool second_sender() { return chance(f_.second_sender_percent); }
  // The next malformed datagram of a fixed rotation (truncated, NaN, wrong root, ...).
  std::string_view next_garbage();

 private:
  bool chance(double percent) {
    if (percent <= 0) return false;
    return std::uniform_real_distribution<double>(0.0, 100.0)(rng_) < percent;
  }
  FaultOptions f_;
  std::mt19937_64 rng_;
  std::size_t garbage_index_ = 0;
};

}  // namespace mint::rsi_sim
