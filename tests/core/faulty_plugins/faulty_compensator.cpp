// A compensator: increment = the error, clamped to max_step; fails as told (one call a tick).
#include "fault_trigger.hpp"

#include <mint/sdk/compensator.hpp>

#include <algorithm>

namespace mint_fault_test {
using namespace mint;

class FaultyCompensator final : public sdk::Compensator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {MINT_FAULT_TRIGGER_PARAMS};
  explicit FaultyCompensator(const sdk::CreateContext& ctx) : trigger_(ctx.params) {}

 protected:
  sdk::Result on_compensate(const sdk::CompensatorInput& in, sdk::Vec3& inc) override {
    const auto m = trigger_.next();
    inc.setZero();
    if (m == FaultTrigger::Mode::error) return sdk::Result::error;
    if (!in.measurement_valid) return sdk::Result::ok;
    inc = in.error_rad;
    const double n = inc.norm();
    if (in.max_step_rad > 0 && n > in.max_step_rad) inc *= in.max_step_rad / n;
    if (m == FaultTrigger::Mode::nan) inc.x() = sdk::kNaN;
    return sdk::Result::ok;
  }
  void on_reset() override {}

 private:
  FaultTrigger trigger_;
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::FaultyCompensator, "faulty", "0.0.1", "proportional, fails as told (fault tests)")
