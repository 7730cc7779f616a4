#pragma once
// Closed-form geometry of the simulated robot: increment limits, the servo's approach. (The
// beam cast against the plane is the world's: plugins/worlds/sim_plane/beam_cast.hpp.)
#include <mint/sdk/types.hpp>

#include <cmath>

namespace mint::sim {

// The increment scaled by k as a screw motion: the same axis and the same fixed line (the pivot
// of a rotation about a point stays put), the angle and the translation along the axis times k.
inline sdk::Pose scale_screw(const sdk::Pose& delta, double k) noexcept {
  const Eigen::AngleAxisd aa(delta.linear());
  const double theta = aa.angle();
  sdk::Pose out = sdk::Pose::Identity();
  if (theta < 1e-12) {
    out.translation() = k * delta.translation();
    return out;
  }
  const sdk::Vec3 u = aa.axis();
  const sdk::Vec3 t = delta.translation();
  const sdk::Vec3 t_along = u.dot(t) * u;
  const sdk::Vec3 t_perp = t - t_along;
  // The point a (perpendicular to u) with (I - R) a = t_perp: the screw's axis passes through it.
  const sdk::Vec3 a = 0.5 * (t_perp + u.cross(t_perp) / std::tan(0.5 * theta));
  const sdk::Mat3 rk = Eigen::AngleAxisd(k * theta, u).toRotationMatrix();
  out.linear() = rk;
  out.translation() = k * t_along + (sdk::Mat3::Identity() - rk) * a;
  return out;
}

// Clips an increment to the per-cycle limits (rotation angle, translation length) by scaling it
// as a screw: the direction of motion is kept, and a rotation about a pivot (the measured spot,
// method.md) stays a rotation about that pivot, only smaller. Returns true if it was clipped.
inline bool clip_increment(sdk::Pose& delta, double max_rotation_rad, double max_translation_mm) noexcept {
  const double theta = Eigen::AngleAxisd(delta.linear()).angle();
  const double length = delta.translation().norm();
  // An increment already limited upstream (the core) lands on the limit up to round-off: not a clip.
  constexpr double kSlack = 1.0 + 1e-9;
  if (theta <= max_rotation_rad * kSlack && length <= max_translation_mm * kSlack) return false;
  double k = theta > max_rotation_rad ? max_rotation_rad / theta : 1.0;
  sdk::Pose scaled = scale_screw(delta, k);
  if (scaled.translation().norm() > max_translation_mm) {
    // The translation grows monotonically with k here: bisect for the largest k that fits.
    double lo = 0.0, hi = k;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      if (scale_screw(delta, mid).translation().norm() > max_translation_mm) hi = mid; else lo = mid;
    }
    scaled = scale_screw(delta, lo);
  }
  delta = scaled;
  return true;
}

// Moves `from` a fraction alpha of the way to `to`: position linearly, rotation by slerp.
inline sdk::Pose approach(const sdk::Pose& from, const sdk::Pose& to, double alpha) noexcept {
  sdk::Pose p = sdk::Pose::Identity();
  p.translation() = from.translation() + alpha * (to.translation() - from.translation());
  const Eigen::Quaterniond qa(from.linear()), qb(to.linear());
  p.linear() = qa.slerp(alpha, qb).toRotationMatrix();
  return p;
}

}  // namespace mint::sim
