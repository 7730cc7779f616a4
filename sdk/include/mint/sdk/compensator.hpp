#pragma once
// Compensator kind (G_C in the paper's Fig. 5): turns the remaining orientation error into the
// rotation increment to command this cycle.
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

namespace mint::sdk {

struct CompensatorInput {
  // Rotation (as a rotation vector, rad) still needed from the predicted pose (the last setpoint
  // plus every increment in flight) to the target, expressed in the module frame S.
  Vec3 error_rad = Vec3::Zero();
  // The same error measured against the current measured pose, without in-flight increments
  // (what a controller that models the delay itself, e.g. a Smith predictor, wants).
  Vec3 measured_error_rad = Vec3::Zero();
  double period_s = 0.012;
  double max_step_rad = 0.0;      // the robot's per-cycle rotation limit (0 = none announced)
  int delay_cycles = 0;           // the robot's transport delay
  bool measurement_valid = true;  // false: hold (the module will command zero anyway)
};

class Compensator : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::compensator;

  // Writes the rotation increment (rotation vector, rad, module frame) for this cycle.
  Result compensate(const CompensatorInput& in, Vec3& increment_rad) noexcept {
    try {
      return on_compensate(in, increment_rad);
    } catch (...) {
      increment_rad.setZero();
      return Result::plugin_threw;
    }
  }
  void reset() noexcept {
    try {
      on_reset();
    } catch (...) {
    }
  }

 protected:
  virtual Result on_compensate(const CompensatorInput& in, Vec3& increment_rad) = 0;
  virtual void on_reset() = 0;
};

}  // namespace mint::sdk
