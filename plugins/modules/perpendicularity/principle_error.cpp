#include "principle_error.hpp"

#include <cmath>

namespace mint::perpendicularity {

double PrincipleError::angle_rad() const { return std::hypot(rx_rad, ry_rad); }

PrincipleError principle_error(sdk::Estimator& est, const std::vector<sdk::Beam>& beams, const sdk::Vec3& drill,
                               double standoff_mm, const SkinCaster& cast) {
  PrincipleError out;
  const sdk::Vec3 skin_origin(drill.x(), drill.y(), standoff_mm);
  std::vector<double> d;
  for (std::size_t i = 0; i < beams.size(); ++i) {
    const double s = cast(sdk::Beam{beams[i].origin_mm - skin_origin, beams[i].direction});
    if (!std::isfinite(s)) {
      out.why = "beam " + std::to_string(i + 1) + " misses the skin";
      return out;
    }
    d.push_back(s);
  }
  sdk::PlaneEstimate e;
  const sdk::Result r = est.estimate(d, e);
  if (sdk::failed(r) || !e.valid) {
    out.why = std::string("the estimator gave no estimate (") + std::string(sdk::to_string(r)) + ")";
    return out;
  }
  out.ok = true;
  out.rx_rad = e.theta_rx_rad;
  out.ry_rad = e.theta_ry_rad;
  return out;
}

SkinCaster closed_form_skin(SkinKind kind, double radius_mm) {
  return [kind, radius_mm](const sdk::Beam& b) {
    const sdk::Vec3 centre(0, 0, radius_mm);  // convex: the centre beyond the skin
    sdk::Vec3 axis = sdk::Vec3::Zero();
    if (kind == SkinKind::cylinder_x) axis = sdk::Vec3::UnitX();
    if (kind == SkinKind::cylinder_y) axis = sdk::Vec3::UnitY();
    auto across = [&](const sdk::Vec3& v) { return sdk::Vec3(v - v.dot(axis) * axis); };
    const sdk::Vec3 dir = b.direction.normalized();
    const sdk::Vec3 w = across(b.origin_mm - centre), dp = across(dir);
    const double a = dp.squaredNorm(), bb = w.dot(dp), c = w.squaredNorm() - radius_mm * radius_mm;
    const double disc = bb * bb - a * c;
    if (!(a > 0.0) || !(disc >= 0.0)) return sdk::kNaN;
    const double s = (-bb - std::sqrt(disc)) / a;
    return s >= 0.0 ? s : sdk::kNaN;
  };
}

const char* to_string(SkinKind kind) {
  switch (kind) {
    case SkinKind::cylinder_x: return "cylinder along x";
    case SkinKind::cylinder_y: return "cylinder along y";
    case SkinKind::sphere: return "sphere";
  }
  return "?";
}

}  // namespace mint::perpendicularity
