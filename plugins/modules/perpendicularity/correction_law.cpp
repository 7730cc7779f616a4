#include "correction_law.hpp"

#include <mint/sdk/geometry.hpp>

#include <cmath>

namespace mint::perpendicularity {

sdk::Pose predicted_flange(const sdk::Pose& fsoll, std::span<const sdk::Pose> in_flight) {
  sdk::Pose p = sdk::rigid(fsoll);
  for (const auto& inc : in_flight) p = p * inc;
  return sdk::rigid(p);
}

sdk::Vec3 rotation_between(const sdk::Vec3& from, const sdk::Vec3& to) {
  const sdk::Vec3 axis = from.cross(to);
  const double s = axis.norm();
  const double c = from.dot(to);
  if (s < 1e-15) {
    if (c > 0) return sdk::Vec3::Zero();
    // opposite: any axis perpendicular to `from`
    sdk::Vec3 perp = from.unitOrthogonal();
    return perp * M_PI;
  }
  return axis / s * std::atan2(s, c);
}

TiltError tilt_error(const sdk::Pose& fist, const sdk::Pose& predicted, const sdk::Pose& flange_T_module,
                     const sdk::Vec3& spot_module_mm, const sdk::Vec3& normal_module) {
  TiltError e;
  const sdk::Pose measured_module = fist * flange_T_module;  // B_H_S at the measurement
  const sdk::Pose predicted_module = predicted * flange_T_module;
  e.spot_base_mm = measured_module * spot_module_mm;  // Eq. 7
  e.normal_base = measured_module.linear() * normal_module;
  e.from_measured_rad = rotation_between(sdk::Vec3::UnitZ(), normal_module.normalized());
  const sdk::Vec3 normal_in_predicted = predicted_module.linear().transpose() * e.normal_base;
  e.from_predicted_rad = rotation_between(sdk::Vec3::UnitZ(), normal_in_predicted.normalized());
  return e;
}

sdk::Pose pivot_increment(const sdk::Pose& predicted, const sdk::Pose& flange_T_module, const sdk::Vec3& rotation_rad,
                          const sdk::Vec3& pivot_base_mm) {
  const double angle = rotation_rad.norm();
  if (angle == 0.0) return sdk::Pose::Identity();
  const sdk::Mat3 module_in_base = predicted.linear() * flange_T_module.linear();
  const sdk::Vec3 axis_base = module_in_base * (rotation_rad / angle);
  sdk::Pose turn = sdk::Pose::Identity();  // Trans(A) * R * Trans(-A)
  turn.linear() = Eigen::AngleAxisd(angle, axis_base).toRotationMatrix();
  turn.translation() = pivot_base_mm - turn.linear() * pivot_base_mm;
  return sdk::rigid(predicted.inverse() * turn * predicted);
}

sdk::Pose pivot_frame(const sdk::Pose& predicted, const sdk::Pose& flange_T_module, const sdk::Vec3& pivot_base_mm) {
  sdk::Pose p = sdk::Pose::Identity();
  p.linear() = flange_T_module.linear();
  p.translation() = sdk::rigid(predicted).inverse() * pivot_base_mm;
  return p;
}

}  // namespace mint::perpendicularity
