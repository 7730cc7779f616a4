// The module kit scripts an input channel over time (ModuleContractOptions::script): a module
// that reads perp.square every tick sees 1 until the scripted cycle and 0 from there on.
#include <mint/testkit/local_host.hpp>
#include <mint/testkit/module_checks.hpp>

#include <gtest/gtest.h>

#include <array>

using namespace mint;

namespace {

// Records what it read of perp.square on each of its first 100 updates with a valid state.
std::array<double, 100> g_read{};
int g_reads = 0;

class SquareReader final : public sdk::Module {
 public:
  explicit SquareReader(const sdk::CreateContext& ctx)
      : channels_(ctx.channels), square_(ctx.channels.find("perp.square")) {}

 protected:
  sdk::DofSet on_claims() const override { return sdk::DofSet::none(); }
  sdk::Result on_update(const sdk::CycleContext& ctx, sdk::ModuleOutput& out) override {
    out = sdk::ModuleOutput{};
    if (ctx.robot && ctx.robot->valid && g_reads < static_cast<int>(g_read.size()))
      g_read[static_cast<std::size_t>(g_reads++)] = channels_.get(square_);
    return sdk::Result::ok;
  }

 private:
  sdk::Channels& channels_;
  sdk::ChannelId square_;
};

}  // namespace

TEST(ModuleKit, ScriptsAnInputChannelOverTime) {
  testkit::LocalHost host;
  testkit::ModuleContractOptions opt;
  opt.cycles = 100;
  opt.inputs = {{"perp.square", 1.0}};
  opt.script = {{"perp.square", 40, 0.0}, {"perp.square", 70, 1.0}};  // lost mid-way, then back
  g_reads = 0;
  const testkit::CheckReport report = testkit::module_checks(
      {[&] { return host.make_class<SquareReader>("{}", "reader"); }, &host.channels, "reader"}, opt);
  EXPECT_TRUE(testkit::all_passed(report));
  ASSERT_EQ(g_reads, 100) << "the drive with a valid state: 100 cycles";
  for (int i = 0; i < 100; ++i) EXPECT_EQ(g_read[static_cast<std::size_t>(i)], i >= 40 && i < 70 ? 0.0 : 1.0) << i;
}
