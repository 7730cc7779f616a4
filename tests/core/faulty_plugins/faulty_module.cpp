// A module that turns the flange by step_deg about its z axis every tick, and fails as told.
#include "fault_trigger.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/module.hpp>

namespace mint_fault_test {
using namespace mint;

class FaultyModule final : public sdk::Module {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      MINT_FAULT_TRIGGER_PARAMS,
      {"step_deg", sdk::ParamType::number, false, "deg", "0.01", "rotation about flange z per tick", 0, 1},
  };
  explicit FaultyModule(const sdk::CreateContext& ctx)
      : trigger_(ctx.params), step_rad_(sdk::deg2rad(ctx.params.number("step_deg"))) {}

 protected:
  sdk::DofSet on_claims() const override { return {sdk::Dof::rz}; }
  sdk::Result on_update(const sdk::CycleContext&, sdk::ModuleOutput& out) override {
    out.correction.delta = sdk::Pose::Identity();
    out.correction.delta.linear() = Eigen::AngleAxisd(step_rad_, sdk::Vec3::UnitZ()).toRotationMatrix();
    out.state = sdk::ModuleState::working;
    switch (trigger_.next()) {
      case FaultTrigger::Mode::error: return sdk::Result::error;
      case FaultTrigger::Mode::nan: out.correction.delta.translation().x() = sdk::kNaN; break;
      default: break;
    }
    return sdk::Result::ok;
  }

 private:
  FaultTrigger trigger_;
  double step_rad_;
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::FaultyModule, "faulty", "0.0.1", "turns about flange z, fails as told (fault tests)")
