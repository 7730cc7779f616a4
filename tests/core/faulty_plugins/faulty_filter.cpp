// A pass-through filter that fails as told (one call a tick).
#include "fault_trigger.hpp"

#include <mint/sdk/filter.hpp>

#include <algorithm>

namespace mint_fault_test {
using namespace mint;

class FaultyFilter final : public sdk::Filter {
 public:
  static constexpr sdk::ParamSpec kParams[] = {MINT_FAULT_TRIGGER_PARAMS};
  explicit FaultyFilter(const sdk::CreateContext& ctx) : trigger_(ctx.params) {}

 protected:
  sdk::Result on_prepare(std::size_t, double) override { return sdk::Result::ok; }
  sdk::Result on_update(std::span<const sdk::DistanceSample> in, std::span<sdk::DistanceSample> out) override {
    const auto m = trigger_.next();
    std::copy(in.begin(), in.end(), out.begin());
    if (m == FaultTrigger::Mode::error) return sdk::Result::error;
    if (m == FaultTrigger::Mode::nan) out[0].distance_mm = sdk::kNaN;
    return sdk::Result::ok;
  }
  void on_reset() override {}

 private:
  FaultTrigger trigger_;
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::FaultyFilter, "faulty", "0.0.1", "pass-through, fails as told (fault tests)")
