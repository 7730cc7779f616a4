#include <mint/plane_math/rotation_step.hpp>
#include <mint/sdk/geometry.hpp>

#include <algorithm>
#include <cmath>

namespace mint::plane_math {

double effective_step_limit(double configured_max_rad, double robot_max_rad) {
  return robot_max_rad > 0.0 ? std::min(configured_max_rad, robot_max_rad) : configured_max_rad;
}

sdk::Vec3 saturate_norm(const sdk::Vec3& v, double max_norm) {
  if (!(max_norm > 0.0)) return sdk::Vec3::Zero();
  const double norm = v.norm();
  return norm > max_norm ? sdk::Vec3(v * (max_norm / norm)) : v;
}

void apply_deadband_xy(const sdk::Vec3& tested, double deadband_x_rad, double deadband_y_rad, sdk::Vec3& increment) {
  if (deadband_x_rad > 0.0 && std::abs(tested.x()) <= deadband_x_rad) increment.x() = 0.0;
  if (deadband_y_rad > 0.0 && std::abs(tested.y()) <= deadband_y_rad) increment.y() = 0.0;
}

double read_max_step_rad(const sdk::Params& params) {
  const double deg = params.number("max_step_deg");
  if (!(deg > 0.0)) params.fail("max_step_deg", "must be greater than 0");
  return sdk::deg2rad(deg);
}

std::array<double, 2> read_deadband_rad(const sdk::Params& params) {
  const auto deg = params.numbers<2>("deadband_deg");
  if (!(deg[0] >= 0.0) || !(deg[1] >= 0.0)) params.fail("deadband_deg", "both tolerances must be >= 0 degrees");
  return {sdk::deg2rad(deg[0]), sdk::deg2rad(deg[1])};
}

bool all_finite(const sdk::Vec3& v) { return v.allFinite(); }

}  // namespace mint::plane_math
