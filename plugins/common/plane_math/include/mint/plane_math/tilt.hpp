#pragma once
// The theta convention of every estimator (docs/conventions.md §Tilt angles: "the rotation about
// S's x and y axes that takes S's z onto the plane's normal"), fixed here as
//
//     n = Ry(theta_ry) * Rx(theta_rx) * e_z = ( sin(ry) cos(rx), -sin(rx), cos(ry) cos(rx) )
//
// i.e. KUKA ABC with A = 0, B = theta_ry, C = theta_rx. For a tilt about one axis this gives
// the signs of docs/conventions.md §Tilt angles:
// theta_rx = +atan((s3 - s1)/L2), theta_ry = -atan((s2 - s1)/L1).
#include <mint/sdk/types.hpp>

namespace mint::plane_math {

struct Tilt {
  double rx_rad = 0.0;
  double ry_rad = 0.0;
};

// Inverse of the convention for a unit normal with n.z > 0 (pointing away from the module):
// rx = atan2(-n.y, hypot(n.x, n.z)), ry = atan2(n.x, n.z).
Tilt tilt_from_normal(const sdk::Vec3& unit_normal);

// Ry(ry) * Rx(rx): its third column is the normal of the convention.
sdk::Mat3 rotation_from_tilt(const Tilt& tilt);

}  // namespace mint::plane_math
