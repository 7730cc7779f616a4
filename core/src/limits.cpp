#include <mint/core/limits.hpp>

#include <mint/sdk/step_limit.hpp>

#include <algorithm>
#include <cmath>

namespace mint::core {

namespace {
double rotation_angle(const sdk::Mat3& R) noexcept {
  // angle from the trace, clamped: robust for the near-identity increments we see
  const double c = std::clamp((R.trace() - 1.0) * 0.5, -1.0, 1.0);
  return std::acos(c);
}

bool exactly_identity(const sdk::Pose& p) noexcept {
  return p.linear() == sdk::Mat3::Identity() && p.translation() == sdk::Vec3::Zero();
}
}  // namespace

LimitOutcome CorrectionLimiter::apply(sdk::Pose& inc) const noexcept {
  // The step and step-change limits follow the one clipping rule (mint/sdk/step_limit.hpp).
  const sdk::StepOutcome step = sdk::limit_step(inc, {limits_.max_step_rotation_rad, limits_.max_step_translation_mm});
  if (step == sdk::StepOutcome::refused) return LimitOutcome::invalid_refused;
  LimitOutcome outcome = step == sdk::StepOutcome::scaled ? LimitOutcome::step_scaled : LimitOutcome::within;
  const sdk::StepLimit change{limits_.max_step_change_rotation_rad, limits_.max_step_change_translation_mm};
  if (!exactly_identity(inc) && sdk::limit_step_change(inc, previous_, change)) outcome = LimitOutcome::rate_limited;
  const sdk::Pose next = total_ * inc;
  const double next_angle = rotation_angle(next.linear());
  const double next_dist = next.translation().norm();
  const double now_angle = rotation_angle(total_.linear());
  const double now_dist = total_.translation().norm();
  const bool rot_out = next_angle > limits_.max_total_rotation_rad && next_angle > now_angle;
  const bool trans_out = next_dist > limits_.max_total_translation_mm && next_dist > now_dist;
  if (rot_out || trans_out) {
    inc.setIdentity();
    return LimitOutcome::total_refused;
  }
  return outcome;
}

}  // namespace mint::core
