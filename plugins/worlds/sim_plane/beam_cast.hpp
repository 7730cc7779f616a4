#pragma once
// Closed-form geometry of the simulated world: a sensor's beam against the plane.
#include <mint/sdk/types.hpp>

#include <cmath>

namespace mint::sim {

// Distance along a beam (given in the flange frame) from its origin to the plane through
// plane_in_base's origin with normal plane_in_base's z; NaN when the beam is parallel to the
// plane (|cos| < 1e-9) or the plane is behind the beam's origin.
inline double cast_beam_mm(const sdk::Pose& flange_in_base, const sdk::Beam& beam_in_flange,
                           const sdk::Pose& plane_in_base) noexcept {
  const sdk::Vec3 o = flange_in_base * beam_in_flange.origin_mm;
  const sdk::Vec3 d = flange_in_base.linear() * beam_in_flange.direction.normalized();
  const sdk::Vec3 n = plane_in_base.linear().col(2);
  const double cos_incidence = n.dot(d);
  if (std::abs(cos_incidence) < 1e-9) return sdk::kNaN;
  const double s = n.dot(plane_in_base.translation() - o) / cos_incidence;
  return s >= 0.0 ? s : sdk::kNaN;
}

}  // namespace mint::sim
