// Delay-aware compensator: commands a fraction `gain` of the error that remains once every
// increment in flight has arrived (gain 1 = deadbeat: the whole error in one increment), limited
// per cycle in rotation and optionally in acceleration with a braking profile, so that a step is
// reached without overshoot despite the transport delay. With `fine_band_deg` the gain applies to
// the first fine_band of the error only and the error beyond it is commanded whole: a large step
// goes at the robot's rate limit, a small error (sensor noise) is averaged by the gain.
#include <mint/plane_math/rotation_step.hpp>
#include <mint/sdk/compensator.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/history.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace {

using namespace mint;
namespace pm = mint::plane_math;

// Longest transport delay the internal prediction can hold (cycles).
constexpr int kMaxDelayCycles = 32;

class Deadbeat final : public sdk::Compensator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"max_step_deg", sdk::ParamType::number, true, "deg", nullptr,
       "largest rotation commanded in one cycle (norm of the increment); the robot's own limit "
       "applies too when smaller",
       0.0, 180.0},
      {"gain", sdk::ParamType::number, false, "1 (per cycle)", "1",
       "fraction of the remaining predicted error commanded each cycle, in (0, 1]; 1 = deadbeat", 0.0, 1.0},
      {"max_accel_deg_per_s2", sdk::ParamType::number, false, "deg/s^2", "0",
       "largest change of the rotation rate; the increment ramps up and brakes so as to stop on "
       "the target; 0 = no limit",
       0.0, 1e9},
      {"prediction", sdk::ParamType::string, false, "", "host",
       "host: use error_rad, the host's prediction over the increments in flight; "
       "internal: measured_error_rad minus this compensator's own last delay_cycles increments "
       "(a Smith predictor, independent of how the host counts in-flight increments)"},
      {"deadband_deg", sdk::ParamType::number_list, false, "deg", "[0, 0]",
       "[x, y] tolerance zone on the measured error per axis"},
      {"fine_band_deg", sdk::ParamType::number, false, "deg", "0",
       "gain acts on the first fine_band_deg of the predicted error; the error beyond it is commanded "
       "whole (gain 1), so a large step goes at the step limit and noise is averaged; 0 = off "
       "(gain on the whole error)",
       0.0, 180.0},
  };

  explicit Deadbeat(const sdk::CreateContext& ctx)
      : max_step_rad_(pm::read_max_step_rad(ctx.params)),
        gain_(ctx.params.number("gain")),
        max_accel_rad_per_s2_(sdk::deg2rad(ctx.params.number("max_accel_deg_per_s2"))),
        internal_prediction_(ctx.params.choice("prediction", {"host", "internal"}) == 1),
        deadband_rad_(pm::read_deadband_rad(ctx.params)),
        fine_band_rad_(sdk::deg2rad(ctx.params.number("fine_band_deg"))) {
    if (!(gain_ > 0.0)) ctx.params.fail("gain", "must be greater than 0");
  }

 protected:
  sdk::Result on_compensate(const sdk::CompensatorInput& in, sdk::Vec3& increment) override {
    increment.setZero();
    if (!pm::all_finite(in.error_rad) || !pm::all_finite(in.measured_error_rad) || !(in.period_s > 0.0) ||
        !std::isfinite(in.period_s)) {
      remember(increment);
      return sdk::Result::invalid_input;
    }
    if (internal_prediction_ && (in.delay_cycles < 0 || in.delay_cycles > kMaxDelayCycles)) {
      remember(increment);
      return sdk::Result::invalid_input;
    }
    if (!in.measurement_valid) {
      remember(increment);
      return sdk::Result::ok;
    }
    sdk::Vec3 e = internal_prediction_ ? sdk::Vec3(in.measured_error_rad - in_flight(in.delay_cycles)) : in.error_rad;
    pm::apply_deadband_xy(in.measured_error_rad, deadband_rad_[0], deadband_rad_[1], e);
    const double remaining = e.norm();
    if (remaining > 0.0) {
      const sdk::Vec3 direction = e / remaining;
      // gain on the fine band, the excess whole: continuous in |e|, g|e| inside the band.
      const double wanted = fine_band_rad_ > 0.0 && remaining > fine_band_rad_
                                ? remaining - (1.0 - gain_) * fine_band_rad_
                                : gain_ * remaining;
      double step = std::min(wanted, pm::effective_step_limit(max_step_rad_, in.max_step_rad));
      if (max_accel_rad_per_s2_ > 0.0) {
        const double a = max_accel_rad_per_s2_ * in.period_s * in.period_s;  // rad per cycle^2
        const double rate_now = std::max(0.0, last_.dot(direction));
        // Largest step v from which braking by `a` every cycle covers at most `remaining`:
        // v + (v - a) + (v - 2a) + ... ~= v^2 / (2a) + v / 2 <= remaining.
        const double braking = a * (std::sqrt(0.25 + 2.0 * remaining / a) - 0.5);
        step = std::min({step, rate_now + a, braking});
      }
      increment = step * direction;
    }
    remember(increment);
    return sdk::Result::ok;
  }

  void on_reset() override {
    history_.clear();
    last_.setZero();
  }

 private:
  // Sum of the last `n` increments this compensator returned (newest first; none before the
  // first): those not yet in the measured pose.
  sdk::Vec3 in_flight(int n) const {
    sdk::Vec3 sum = sdk::Vec3::Zero();
    const std::size_t k = std::min(static_cast<std::size_t>(n), history_.size());
    for (std::size_t i = 0; i < k; ++i) sum += history_.ago(i);
    return sum;
  }
  void remember(const sdk::Vec3& u) {
    history_.push(u);
    last_ = u;
  }

  double max_step_rad_;
  double gain_;
  double max_accel_rad_per_s2_;
  bool internal_prediction_;
  std::array<double, 2> deadband_rad_;
  double fine_band_rad_;
  sdk::History<sdk::Vec3, kMaxDelayCycles> history_{sdk::Vec3::Zero()};
  sdk::Vec3 last_ = sdk::Vec3::Zero();
};

}  // namespace

MINT_PLUGIN(Deadbeat, "deadbeat", "1.1.0",
            "delay-aware deadbeat: a fraction of the predicted error, rate- and acceleration-limited")
