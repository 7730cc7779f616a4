#pragma once
// The controller's correction state in relative mode: every accepted RKorr is a flange-frame
// increment, C <- C * delta. The setpoint (RSol) shows the correction of the reply to packet j in
// packet j + `setpoint_delay_cycles` (1: the next packet); the actual pose (RIst) in packet
// j + `delay_cycles`, the transport delay the paper measured (2 x 12 ms) and the one sim_kuka's
// transport_delay_cycles counts; optionally followed by a first-order servo lag.
#include <mint/sdk/history.hpp>
#include <mint/sdk/types.hpp>

#include <cstdint>

namespace mint::rsi_sim {

class CorrectionIntegrator {
 public:
  // servo_alpha in (0, 1]: the fraction of the remaining way RIst moves each cycle (1: no lag).
  // Both delays in 1 .. sdk::kMaxInFlightCycles - 1.
  explicit CorrectionIntegrator(int delay_cycles, int setpoint_delay_cycles = 1, double servo_alpha = 1.0);

  // Closes a cycle with the increment accepted for its packet (identity when none).
  void commit_cycle(const sdk::Pose& increment) noexcept;

  // All accepted increments: the setpoint's correction.
  const sdk::Pose& commanded() const noexcept { return total_; }
  // The increments accepted `setpoint_delay_cycles` or more cycles ago: the setpoint (RSol).
  sdk::Pose setpoint() const noexcept { return after_delay(setpoint_delay_); }
  // The increments accepted `delay_cycles` or more cycles ago, through the servo lag: RIst.
  sdk::Pose executed() const noexcept { return servo_alpha_ < 1.0 ? lagged_ : after_delay(delay_); }
  std::uint64_t cycles() const noexcept { return committed_; }

 private:
  sdk::Pose after_delay(int delay_cycles) const noexcept;

  int delay_;
  int setpoint_delay_;
  double servo_alpha_;
  sdk::History<sdk::Pose, sdk::kMaxInFlightCycles> history_;  // the totals after each commit
  sdk::Pose lagged_ = sdk::Pose::Identity();
  sdk::Pose total_ = sdk::Pose::Identity();
  std::uint64_t committed_ = 0;
};

}  // namespace mint::rsi_sim
