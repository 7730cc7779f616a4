#pragma once
// Filling sdk::PlaneEstimate the same way in every estimator.
#include <mint/plane_math/tilt.hpp>
#include <mint/sdk/types.hpp>

#include <span>

namespace mint::plane_math {

// origin, R, normal = R's z column, the thetas of that normal (tilt.hpp), quality, valid = true.
void write_estimate(const sdk::Vec3& origin_mm, const sdk::Mat3& R, double quality, sdk::PlaneEstimate& out);

// valid = false and NaN angles and quality, so nobody uses a stale value by mistake.
void write_invalid(sdk::PlaneEstimate& out);

// True when no beam meets the plane of normal `n` at an incidence (angle between beam and normal)
// above the limit whose cosine is `min_cos_incidence`: at grazing incidence a spot moves without
// bound for a small tilt, and at 90 degrees the beam never meets the plane.
bool beams_meet_plane(std::span<const sdk::Beam> beams, const sdk::Vec3& n, double min_cos_incidence);

}  // namespace mint::plane_math
