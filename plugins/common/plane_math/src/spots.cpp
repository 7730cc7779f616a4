#include <mint/plane_math/spots.hpp>

#include <cmath>

namespace mint::plane_math {

sdk::Result spots_from_distances(std::span<const sdk::Beam> beams, std::span<const double> distances_mm,
                                 std::span<sdk::Vec3> spots) {
  if (distances_mm.size() != beams.size() || spots.size() != beams.size()) return sdk::Result::invalid_input;
  for (std::size_t i = 0; i < beams.size(); ++i) {
    const double s = distances_mm[i];
    if (std::isnan(s)) return sdk::Result::invalid_input;
    if (std::isinf(s)) return sdk::Result::degenerate;
    spots[i] = beams[i].origin_mm + s * beams[i].direction;
  }
  return sdk::Result::ok;
}

}  // namespace mint::plane_math
