#include <mint/plane_math/estimate.hpp>

#include <cmath>

namespace mint::plane_math {

void write_estimate(const sdk::Vec3& origin_mm, const sdk::Mat3& R, double quality, sdk::PlaneEstimate& out) {
  out.origin_mm = origin_mm;
  out.R = R;
  out.normal = R.col(2);
  const Tilt t = tilt_from_normal(out.normal);
  out.theta_rx_rad = t.rx_rad;
  out.theta_ry_rad = t.ry_rad;
  out.quality = quality;
  out.valid = true;
}

void write_invalid(sdk::PlaneEstimate& out) {
  out.theta_rx_rad = sdk::kNaN;
  out.theta_ry_rad = sdk::kNaN;
  out.quality = sdk::kNaN;
  out.valid = false;
}

bool beams_meet_plane(std::span<const sdk::Beam> beams, const sdk::Vec3& n, double min_cos_incidence) {
  for (const auto& b : beams)
    if (!(std::abs(b.direction.dot(n)) >= min_cos_incidence)) return false;
  return true;
}

}  // namespace mint::plane_math
