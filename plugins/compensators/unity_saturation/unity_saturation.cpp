// The paper's compensator G_C: unit gain on the remaining error, saturated at the per-cycle
// rotation limit, with a tolerance zone (dead zone) per axis.
#include <mint/plane_math/rotation_step.hpp>
#include <mint/sdk/compensator.hpp>

#include <string>

namespace {

using namespace mint;
namespace pm = mint::plane_math;

class UnitySaturation final : public sdk::Compensator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"max_step_deg", sdk::ParamType::number, true, "deg", nullptr,
       "largest rotation commanded in one cycle (norm of the increment); the robot's own limit "
       "applies too when smaller",
       0.0, 180.0},
      {"deadband_deg", sdk::ParamType::number_list, false, "deg", "[0, 0]",
       "[x, y] tolerance zone per axis: no correction about an axis while its error is inside "
       "(paper: [0.5, 1.5])"},
      {"deadband_on", sdk::ParamType::string, false, "", "measured",
       "which error the zone tests: measured (the measured deviation, as in the paper) or "
       "predicted (after in-flight increments)"},
  };

  explicit UnitySaturation(const sdk::CreateContext& ctx)
      : max_step_rad_(pm::read_max_step_rad(ctx.params)),
        deadband_rad_(pm::read_deadband_rad(ctx.params)),
        deadband_on_measured_(ctx.params.choice("deadband_on", {"measured", "predicted"}) == 0) {}

 protected:
  sdk::Result on_compensate(const sdk::CompensatorInput& in, sdk::Vec3& increment) override {
    increment.setZero();
    if (!in.measurement_valid) return sdk::Result::ok;
    if (!pm::all_finite(in.error_rad) || !pm::all_finite(in.measured_error_rad)) return sdk::Result::invalid_input;
    sdk::Vec3 u = in.error_rad;  // unit gain
    pm::apply_deadband_xy(deadband_on_measured_ ? in.measured_error_rad : in.error_rad, deadband_rad_[0],
                          deadband_rad_[1], u);
    increment = pm::saturate_norm(u, pm::effective_step_limit(max_step_rad_, in.max_step_rad));
    return sdk::Result::ok;
  }
  void on_reset() override {}

 private:
  double max_step_rad_;
  std::array<double, 2> deadband_rad_;
  bool deadband_on_measured_;
};

}  // namespace

MINT_PLUGIN(UnitySaturation, "unity_saturation", "1.0.0",
            "unit gain on the remaining error, saturated per cycle, tolerance zone per axis (paper)")
