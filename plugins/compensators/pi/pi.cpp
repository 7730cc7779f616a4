// PI compensator on the predicted error, with saturation and anti-windup by conditional
// integration (the integral only moves when that does not push further into saturation).
#include <mint/plane_math/rotation_step.hpp>
#include <mint/sdk/compensator.hpp>

#include <cmath>

namespace {

using namespace mint;
namespace pm = mint::plane_math;

class Pi final : public sdk::Compensator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"max_step_deg", sdk::ParamType::number, true, "deg", nullptr,
       "largest rotation commanded in one cycle (norm of the increment); the robot's own limit "
       "applies too when smaller",
       0.0, 180.0},
      {"kp", sdk::ParamType::number, true, "1 (per cycle)", nullptr,
       "fraction of the predicted error commanded each cycle; stable in (0, 2), 1 = deadbeat", 0.0, 2.0},
      {"ki", sdk::ParamType::number, true, "1/s", nullptr,
       "integral gain: increment += ki * integral of the predicted error over time (rad*s)", 0.0, 1e6},
      {"deadband_deg", sdk::ParamType::number_list, false, "deg", "[0, 0]",
       "[x, y] tolerance zone on the measured error per axis"},
  };

  explicit Pi(const sdk::CreateContext& ctx)
      : max_step_rad_(pm::read_max_step_rad(ctx.params)),
        kp_(ctx.params.number("kp")),
        ki_(ctx.params.number("ki")),
        deadband_rad_(pm::read_deadband_rad(ctx.params)) {
    if (!(kp_ < 2.0)) ctx.params.fail("kp", "must be below 2 (the loop on the predicted error is unstable beyond)");
  }

 protected:
  sdk::Result on_compensate(const sdk::CompensatorInput& in, sdk::Vec3& increment) override {
    increment.setZero();
    if (!in.measurement_valid) return sdk::Result::ok;  // hold the integral
    if (!pm::all_finite(in.error_rad) || !pm::all_finite(in.measured_error_rad) || !(in.period_s > 0.0) ||
        !std::isfinite(in.period_s))
      return sdk::Result::invalid_input;
    sdk::Vec3 e = in.error_rad;
    pm::apply_deadband_xy(in.measured_error_rad, deadband_rad_[0], deadband_rad_[1], e);
    const double limit = pm::effective_step_limit(max_step_rad_, in.max_step_rad);
    const sdk::Vec3 held = kp_ * e + ki_ * integral_;
    const sdk::Vec3 candidate_integral = integral_ + e * in.period_s;
    const sdk::Vec3 candidate = kp_ * e + ki_ * candidate_integral;
    // Anti-windup: integrate while unsaturated, or when integrating reduces the saturation.
    if (candidate.norm() <= limit || candidate.norm() < held.norm()) integral_ = candidate_integral;
    increment = pm::saturate_norm(kp_ * e + ki_ * integral_, limit);
    return sdk::Result::ok;
  }
  void on_reset() override { integral_.setZero(); }

 private:
  double max_step_rad_;
  double kp_;
  double ki_;
  std::array<double, 2> deadband_rad_;
  sdk::Vec3 integral_ = sdk::Vec3::Zero();  // rad*s
};

}  // namespace

MINT_PLUGIN(Pi, "pi", "1.0.0", "PI on the predicted error, saturated per cycle, anti-windup by conditional integration")
