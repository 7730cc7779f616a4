// An estimator that reports a plane tilted by tilt_deg about S's x, whatever the distances, and
// fails as told (2 calls a tick in the perpendicularity module: raw, then filtered).
#include "fault_trigger.hpp"

#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>

namespace mint_fault_test {
using namespace mint;

class FaultyEstimator final : public sdk::Estimator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      MINT_FAULT_TRIGGER_PARAMS,
      {"tilt_deg", sdk::ParamType::number, false, "deg", "2", "the reported tilt about x", -10, 10},
  };
  explicit FaultyEstimator(const sdk::CreateContext& ctx)
      : trigger_(ctx.params), tilt_rad_(sdk::deg2rad(ctx.params.number("tilt_deg"))) {}

 protected:
  sdk::Result on_set_geometry(std::span<const sdk::Beam>, std::string*) override { return sdk::Result::ok; }
  sdk::Result on_estimate(std::span<const double> d, sdk::PlaneEstimate& out) override {
    const auto m = trigger_.next();
    if (m == FaultTrigger::Mode::error) return sdk::Result::error;
    if (m == FaultTrigger::Mode::degenerate) {
      out.valid = false;
      return sdk::Result::degenerate;
    }
    out.R = Eigen::AngleAxisd(tilt_rad_, sdk::Vec3::UnitX()).toRotationMatrix();
    out.normal = out.R.col(2);
    out.origin_mm = sdk::Vec3(0, 0, d[0]);
    out.theta_rx_rad = m == FaultTrigger::Mode::nan ? sdk::kNaN : tilt_rad_;
    if (m == FaultTrigger::Mode::nan) out.normal = sdk::Vec3::Constant(sdk::kNaN);
    out.theta_ry_rad = 0;
    out.quality = 0;
    out.valid = true;
    return sdk::Result::ok;
  }

 private:
  FaultTrigger trigger_;
  double tilt_rad_;
};
}  // namespace mint_fault_test

MINT_PLUGIN(mint_fault_test::FaultyEstimator, "faulty", "0.0.1", "fixed tilt, fails as told (fault tests)")
