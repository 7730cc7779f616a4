#include <mint/plane_math/beams.hpp>
#include <mint/plane_math/plane_fit.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace mint::plane_math {

namespace {
void tell(std::string* why, std::string text) {
  if (why) *why = std::move(text);
}
}  // namespace

bool beams_well_formed(std::span<const sdk::Beam> beams, std::size_t min_beams, std::string* why) {
  if (beams.size() < min_beams) {
    tell(why, "needs at least " + std::to_string(min_beams) + " beams, got " + std::to_string(beams.size()));
    return false;
  }
  if (beams.size() > sdk::kMaxSensors) {
    tell(why, "at most " + std::to_string(sdk::kMaxSensors) + " beams, got " + std::to_string(beams.size()));
    return false;
  }
  for (std::size_t i = 0; i < beams.size(); ++i) {
    const auto& b = beams[i];
    if (!b.origin_mm.allFinite() || !b.direction.allFinite()) {
      tell(why, "beam " + std::to_string(i) + " (S" + std::to_string(i + 1) + ") is not finite");
      return false;
    }
    if (std::abs(b.direction.norm() - 1.0) > kUnitTolerance) {
      tell(why, "beam " + std::to_string(i) + " (S" + std::to_string(i + 1) +
                    ") direction is not a unit vector (norm " + std::to_string(b.direction.norm()) + ")");
      return false;
    }
  }
  return true;
}

bool beams_coplanar(std::span<const sdk::Beam> beams) {
  // Two points per beam, the second one a layout-sized step along it, then a plane fit: the
  // beams are coplanar when those points have no thickness compared with their spread.
  double size = 1.0;
  for (const auto& p : beams)
    for (const auto& q : beams) size = std::max(size, (p.origin_mm - q.origin_mm).norm());
  std::array<sdk::Vec3, 2 * sdk::kMaxSensors> points;
  const std::size_t n = std::min(beams.size(), sdk::kMaxSensors);
  for (std::size_t i = 0; i < n; ++i) {
    points[2 * i] = beams[i].origin_mm;
    points[2 * i + 1] = beams[i].origin_mm + size * beams[i].direction;
  }
  PlaneFitResult fit;
  if (!fit_plane(std::span<const sdk::Vec3>(points.data(), 2 * n), fit)) return true;
  return fit.rms_residual_mm <= 1e-7 * size;
}

sdk::Vec3 mean_direction(std::span<const sdk::Beam> beams) {
  sdk::Vec3 sum = sdk::Vec3::Zero();
  for (const auto& b : beams) sum += b.direction;
  const double norm = sum.norm();
  return norm > 0.0 ? sdk::Vec3(sum / norm) : sdk::Vec3::UnitZ();
}

}  // namespace mint::plane_math
