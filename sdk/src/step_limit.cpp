#include <mint/sdk/step_limit.hpp>

#include <algorithm>
#include <cmath>

namespace mint::sdk {

bool is_rigid(const Pose& p) noexcept {
  if (!p.matrix().allFinite()) return false;
  const Mat3 R = p.linear();
  if ((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6) return false;
  return std::abs(R.determinant() - 1.0) <= 1e-6;
}

double step_scale(double angle_rad, double length_mm, const StepLimit& limit) noexcept {
  const double within = 1.0 + limit.tolerance;
  const bool rotation_over = angle_rad > limit.max_rotation_rad * within;
  const bool translation_over = length_mm > limit.max_translation_mm * within;
  if (!rotation_over && !translation_over) return 1.0;
  double f = 1.0;
  if (angle_rad > limit.max_rotation_rad) f = std::min(f, limit.max_rotation_rad / angle_rad);
  if (length_mm > limit.max_translation_mm) f = std::min(f, limit.max_translation_mm / length_mm);
  return f;
}

StepOutcome limit_step(Pose& increment, const StepLimit& limit) noexcept {
  if (!is_rigid(increment)) {
    increment.setIdentity();
    return StepOutcome::refused;
  }
  const Eigen::AngleAxisd aa(increment.linear());
  const double f = step_scale(std::abs(aa.angle()), increment.translation().norm(), limit);
  if (f >= 1.0) return StepOutcome::within;
  increment.linear() = Eigen::AngleAxisd(aa.angle() * f, aa.axis()).toRotationMatrix();
  increment.translation() *= f;
  return StepOutcome::scaled;
}

Vec3 rotation_vector(const Mat3& R) noexcept {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Mat3 rotation_from_vector(const Vec3& w) noexcept {
  const double a = w.norm();
  if (a < 1e-300) return Mat3::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

// Rotation vectors and translations are blended linearly: for the small increments of a
// correction stream this keeps both within the step limits (the blend of two vectors within a
// ball stays in it) and keeps a pivot's translation consistent with its rotation to first order.
bool limit_step_change(Pose& increment, const Pose& previous, const StepLimit& change) noexcept {
  const Vec3 w0 = rotation_vector(previous.linear());
  const Vec3 w1 = rotation_vector(increment.linear());
  const Vec3 dw = w1 - w0;
  const Vec3 dt = increment.translation() - previous.translation();
  const double g = step_scale(dw.norm(), dt.norm(), change);
  if (g >= 1.0) return false;
  increment.linear() = rotation_from_vector(w0 + g * dw);
  increment.translation() = previous.translation() + g * dt;
  return true;
}

}  // namespace mint::sdk
