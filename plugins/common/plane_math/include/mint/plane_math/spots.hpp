#pragma once
// The measured spots: P_i = origin_i + s_i * direction_i (paper Eq. 6, general form;
// docs/conventions.md §Measured spots).
#include <mint/sdk/result.hpp>
#include <mint/sdk/types.hpp>

#include <span>

namespace mint::plane_math {

// Writes one spot per beam into `spots` (same size as `beams`). A NaN distance is a missing
// measurement (invalid_input); an infinite one is a spot at infinity, i.e. a beam parallel to the
// surface (degenerate). Sizes that differ are invalid_input. Never allocates.
sdk::Result spots_from_distances(std::span<const sdk::Beam> beams, std::span<const double> distances_mm,
                                 std::span<sdk::Vec3> spots);

}  // namespace mint::plane_math
