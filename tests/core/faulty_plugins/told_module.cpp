// A module that asks for the same translation every tick and writes what the core told it of
// its previous command (sdk::CycleContext::own) into its channels, so a test reads from run.csv
// what a module sees: masked, held, limited, the factor the limits left and what was applied.
#include <mint/sdk/module.hpp>

#include <string>

namespace mint_fault_test {
using namespace mint;

class ToldModule final : public sdk::Module {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"step_mm", sdk::ParamType::number, false, "mm", "0.5", "translation along flange x asked every tick", 0, 100},
  };
  explicit ToldModule(const sdk::CreateContext& ctx) : channels_(ctx.channels), step_mm_(ctx.params.number("step_mm")) {
    const std::string p(ctx.instance_name);
    masked_ = ctx.channels.add(p + ".told_masked");
    held_ = ctx.channels.add(p + ".told_held");
    limited_ = ctx.channels.add(p + ".told_limited");
    sent_ = ctx.channels.add(p + ".told_sent");
    factor_ = ctx.channels.add(p + ".told_factor");
    applied_ = ctx.channels.add(p + ".told_applied_x_mm");
  }

 protected:
  sdk::DofSet on_claims() const override { return {sdk::Dof::x}; }
  sdk::Result on_update(const sdk::CycleContext& ctx, sdk::ModuleOutput& out) override {
    channels_.set(masked_, ctx.own.masked);
    channels_.set(held_, ctx.own.held ? 1.0 : 0.0);
    channels_.set(limited_, ctx.own.limited ? 1.0 : 0.0);
    channels_.set(sent_, ctx.own.sent ? 1.0 : 0.0);
    channels_.set(factor_, ctx.own.limit_factor);
    channels_.set(applied_, ctx.own.applied.translation().x());
    out.correction.delta.translation().x() = step_mm_;
    out.state = sdk::ModuleState::working;
    return sdk::Result::ok;
  }

 private:
  sdk::Channels& channels_;
  double step_mm_;
  sdk::OwnedChannel masked_, held_, limited_, sent_, factor_, applied_;
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::ToldModule, "told", "0.0.1",
            "asks for a translation along x, records what the core told it (module interplay test)")
