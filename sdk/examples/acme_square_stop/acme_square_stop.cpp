// acme_square_stop: ends the run once another module has reported square for N cycles in a row.
// An example of an out-of-tree module: it reads another module's channel and asks for a stop.
#include <mint/sdk/module.hpp>
#include <mint/sdk/plugin.hpp>

#include <cstdint>
#include <string>

namespace acme {

using namespace mint::sdk;

class SquareStop final : public Module {
 public:
  static constexpr ParamSpec kParams[] = {
      {"watch", ParamType::string, true, "", nullptr,
       "instance name of the perpendicularity module (reads <watch>.square)"},
      {"cycles", ParamType::integer, true, "cycles", nullptr, "square this many cycles in a row, then stop", 1, 1e7},
  };

  explicit SquareStop(const CreateContext& ctx) : channels_(ctx.channels) {
    const std::string watched = ctx.params.string("watch") + ".square";
    square_ = ctx.channels.find(watched);
    if (square_ == kNoChannel)
      ctx.params.fail("watch", "no channel '" + watched + "': list the watched module before this one");
    cycles_ = ctx.params.integer("cycles");
    run_ch_ = ctx.channels.add(std::string(ctx.instance_name) + ".square_run");
    acted_ch_ = ctx.channels.add(std::string(ctx.instance_name) + ".acted");  // 1: asked for the stop
  }

 protected:
  // It only watches and asks for a stop: it commands no degree of freedom.
  DofSet on_claims() const override { return DofSet::none(); }

  Result on_activate() override {
    run_ = 0;
    return Result::ok;
  }
  Result on_update(const CycleContext& ctx, ModuleOutput& out) override {
    out = ModuleOutput{};
    const bool valid = ctx.robot && ctx.robot->valid;
    run_ = valid && channels_.get(square_) == 1.0 ? run_ + 1 : 0;
    channels_.set(run_ch_, static_cast<double>(run_));
    channels_.set(acted_ch_, run_ >= cycles_ ? 1.0 : 0.0);
    if (run_ >= cycles_) {
      out.correction.stop_requested = true;
      out.state = ModuleState::done;
    }
    return Result::ok;
  }

 private:
  Channels& channels_;
  ChannelId square_ = kNoChannel;   // another module's: read only
  OwnedChannel run_ch_, acted_ch_;  // its own: add() gave them
  std::int64_t cycles_ = 1, run_ = 0;
};

}  // namespace acme

MINT_PLUGIN(acme::SquareStop, "acme_square_stop", "0.1.0",
            "Stops the run once a module has been square for N cycles (example module)")
