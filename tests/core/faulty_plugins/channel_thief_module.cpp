// A module that tries to take another plugin's channel: it cannot write one it found (there is
// no set() for a ChannelId: that would not compile), so it tries to add the name itself. The
// host refuses that while the module is created (tests/core/arbitration_test.cpp).
#include <mint/sdk/module.hpp>

#include <string>

namespace mint_fault_test {
using namespace mint;

class ChannelThief final : public sdk::Module {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"steal", sdk::ParamType::string, true, "", nullptr, "the channel it adds, e.g. perp.square"},
  };
  explicit ChannelThief(const sdk::CreateContext& ctx) : stolen_(ctx.channels.add(ctx.params.string("steal"))) {}

 protected:
  sdk::DofSet on_claims() const override { return sdk::DofSet::none(); }
  sdk::Result on_update(const sdk::CycleContext&, sdk::ModuleOutput& out) override {
    out.state = sdk::ModuleState::working;
    return sdk::Result::ok;
  }

 private:
  sdk::OwnedChannel stolen_;
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::ChannelThief, "channel_thief", "0.0.1",
            "adds a channel named after another plugin (the channel owner test)")
