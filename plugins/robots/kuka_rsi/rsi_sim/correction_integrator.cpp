#include "correction_integrator.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace mint::rsi_sim {

CorrectionIntegrator::CorrectionIntegrator(int delay_cycles, int setpoint_delay_cycles, double servo_alpha)
    : delay_(delay_cycles), setpoint_delay_(setpoint_delay_cycles), servo_alpha_(servo_alpha) {
  if (delay_cycles < 1) throw std::invalid_argument("delay_cycles must be at least 1");
  if (setpoint_delay_cycles < 1) throw std::invalid_argument("setpoint_delay_cycles must be at least 1");
  if (!(servo_alpha > 0.0 && servo_alpha <= 1.0)) throw std::invalid_argument("servo_alpha must be in (0, 1]");
  if (static_cast<std::size_t>(std::max(delay_cycles, setpoint_delay_cycles)) >= sdk::kMaxInFlightCycles)
    throw std::invalid_argument("delays of at most " + std::to_string(sdk::kMaxInFlightCycles - 1) +
                                " cycles are kept");
}

void CorrectionIntegrator::commit_cycle(const sdk::Pose& increment) noexcept {
  total_ = total_ * increment;
  // Re-orthonormalise now and then: thousands of products drift off SO(3) by rounding.
  if (committed_ % 1024 == 1023) {
    const Eigen::Quaterniond q(total_.linear());
    total_.linear() = q.normalized().toRotationMatrix();
  }
  history_.push(total_);
  ++committed_;
  if (servo_alpha_ < 1.0) {
    // The servo: RIst moves a fixed fraction of the way to the delayed setpoint each cycle.
    const sdk::Pose target = after_delay(delay_);
    lagged_.translation() += servo_alpha_ * (target.translation() - lagged_.translation());
    const Eigen::Quaterniond from(lagged_.linear()), to(target.linear());
    lagged_.linear() = from.slerp(servo_alpha_, to).normalized().toRotationMatrix();
  }
}

sdk::Pose CorrectionIntegrator::after_delay(int delay_cycles) const noexcept {
  // Packet n is sent right after commit n, the reply to packet n-1 (committed_ = n). The reply
  // to packet j is to show in packet j + delay, so packet n shows the replies to packets
  // 0 .. n - delay: the total after n - delay + 1 commits, which is delay - 1 pushes before the
  // newest (the total after committed_ commits). As sim_kuka counts its transport delay.
  const auto d = static_cast<std::uint64_t>(delay_cycles);
  if (committed_ < d) return sdk::Pose::Identity();  // no reply old enough yet
  return history_.ago(d - 1);
}

}  // namespace mint::rsi_sim
