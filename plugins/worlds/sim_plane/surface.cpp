#include "surface.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mint::sim {

namespace {

using sdk::Vec3;

constexpr double kFarMm = 1e5;  // no beam of this world reaches further

// The roots of A s^2 + 2 B s + C = 0 (A > 0), smaller first, computed without cancellation.
bool quadratic_roots(double a, double b, double c, double& lo, double& hi) {
  const double disc = b * b - a * c;
  if (!(disc >= 0.0)) return false;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {
    lo = hi = 0.0;
    return true;
  }
  const double r1 = q / a, r2 = c / q;
  lo = std::min(r1, r2);
  hi = std::max(r1, r2);
  return true;
}

class Plane final : public Surface {
 public:
  SurfaceHit cast(const Vec3& o, const Vec3& d) const noexcept override {
    SurfaceHit h;
    if (!(o.z() <= 0.0) || std::abs(d.z()) < 1e-9) return h;  // inside the part, or parallel
    const double s = -o.z() / d.z();
    if (s >= 0.0 && s <= kFarMm) h.distance_mm = s;
    return h;
  }
  OriginCurvature curvature_at_origin() const noexcept override { return {}; }
  std::string describe() const override { return "plane"; }
};

// Cylinder (project_along_axis) and sphere: the points at distance R from a centre line or a
// centre point. Convex: the centre is beyond the skin (+R along z) and the module outside;
// concave: the centre is on the module's side (-R) and the module inside.
class Quadric final : public Surface {
 public:
  Quadric(double radius_mm, const Vec3& axis, bool is_cylinder, bool convex)
      : r_(radius_mm),
        axis_(axis),
        cylinder_(is_cylinder),
        convex_(convex),
        centre_(0.0, 0.0, convex ? radius_mm : -radius_mm) {}

  SurfaceHit cast(const Vec3& o, const Vec3& d) const noexcept override {
    SurfaceHit h;
    const Vec3 w = across(o - centre_), dp = across(d);
    const double a = dp.squaredNorm();
    if (a < 1e-18) return h;  // along the axis: never meets the skin
    const double c = w.squaredNorm() - r_ * r_;
    // Convex: the module outside (c >= 0); concave: inside (c <= 0). Else it is in the part.
    if (convex_ ? !(c >= 0.0) : !(c <= 0.0)) return h;
    double lo = 0, hi = 0;
    if (!quadratic_roots(a, w.dot(dp), c, lo, hi)) return h;
    const double s = convex_ ? lo : hi;  // entering from outside; leaving from inside
    if (!(s >= 0.0 && s <= kFarMm)) return h;
    const Vec3 p = o + s * d;
    const Vec3 radial = across(p - centre_);  // from the centre line (or point) to p
    // The skin is the half of the cylinder or sphere that faces the module.
    if (convex_ ? radial.z() > 0.0 : radial.z() < 0.0) return h;
    h.distance_mm = s;
    h.normal = (convex_ ? -radial : radial).normalized();
    return h;
  }

  OriginCurvature curvature_at_origin() const noexcept override {
    const double k = (convex_ ? 1.0 : -1.0) / r_;
    OriginCurvature c;
    c.k1_per_mm = k;
    c.k2_per_mm = cylinder_ ? 0.0 : k;
    c.dir1 = cylinder_ ? Vec3(axis_.cross(Vec3::UnitZ())) : Vec3::UnitX();
    return c;
  }
  std::string describe() const override {
    if (!cylinder_) return fmt::format("sphere R {} mm, {}", r_, convex_ ? "convex" : "concave");
    return fmt::format("cylinder R {} mm, axis ({}, {}, {}), {}", r_, axis_.x(), axis_.y(), axis_.z(),
                       convex_ ? "convex" : "concave");
  }

 private:
  Vec3 across(const Vec3& v) const noexcept { return cylinder_ ? Vec3(v - v.dot(axis_) * axis_) : v; }

  double r_;
  Vec3 axis_;
  bool cylinder_, convex_;
  Vec3 centre_;
};

// A torus whose outer equator passes through the origin: the ring (radius R, the larger
// principal radius) runs along `ring`, the tube (radius r) across it, the torus axis along
// `axis` = the direction of the smaller radius. Convex: the module outside the tube; concave
// (centre on the module's side): inside it.
class Torus final : public Surface {
 public:
  Torus(double radius_x_mm, double radius_y_mm, bool convex) : rx_(radius_x_mm), ry_(radius_y_mm), convex_(convex) {
    const bool ring_along_x = radius_x_mm >= radius_y_mm;
    axis_ = ring_along_x ? Vec3::UnitY() : Vec3::UnitX();
    const double ring = std::max(radius_x_mm, radius_y_mm);
    tube_ = std::min(radius_x_mm, radius_y_mm);
    centre_circle_ = ring - tube_;
    centre_ = Vec3(0.0, 0.0, convex ? ring : -ring);
  }

  SurfaceHit cast(const Vec3& o, const Vec3& d) const noexcept override {
    SurfaceHit h;
    // g > 0 on the module's side, < 0 in the part; |g| is the exact distance to the skin, so
    // stepping by it never crosses the skin (sphere tracing).
    double s = 0.0, g = side(o);
    if (!(g > 0.0)) return h;
    for (int i = 0; i < 400 && g > 1e-7; ++i) {
      s += g;
      if (s > kFarMm) return h;
      g = side(o + s * d);
    }
    for (int i = 0; i < 4; ++i) {  // Newton on g(s), from just before the skin
      const Vec3 p = o + s * d;
      const double slope = side_gradient(p).dot(d);
      if (!(std::abs(slope) > 1e-12)) break;
      s -= side(p) / slope;
    }
    const Vec3 p = o + s * d;
    if (!(std::abs(side(p)) < 1e-9) || s < 0.0) return h;
    if (convex_ ? p.z() > centre_.z() : p.z() < centre_.z()) return h;  // the half facing the module
    h.distance_mm = s;
    h.normal = -side_gradient(p).normalized();  // into the part: where g decreases
    return h;
  }

  OriginCurvature curvature_at_origin() const noexcept override {
    const double sign = convex_ ? 1.0 : -1.0;
    return {sign / rx_, sign / ry_, Vec3::UnitX()};
  }
  std::string describe() const override {
    return fmt::format("torus R {} mm along x, {} mm along y, {}", rx_, ry_, convex_ ? "convex" : "concave");
  }

 private:
  // Signed distance to the tube's surface, positive outside the tube.
  double tube_distance(const Vec3& p, Vec3* gradient) const noexcept {
    const Vec3 q = p - centre_;
    const double t = q.dot(axis_);
    const Vec3 radial = q - t * axis_;
    const double m = radial.norm();
    const Vec3 ru = m > 0.0 ? Vec3(radial / m) : Vec3(Vec3::UnitZ());
    const double dm = m - centre_circle_;
    const double dc = std::hypot(dm, t);
    if (gradient) *gradient = dc > 0.0 ? Vec3((dm * ru + t * axis_) / dc) : Vec3(ru);
    return dc - tube_;
  }
  double side(const Vec3& p) const noexcept {
    const double sd = tube_distance(p, nullptr);
    return convex_ ? sd : -sd;
  }
  Vec3 side_gradient(const Vec3& p) const noexcept {
    Vec3 g;
    tube_distance(p, &g);
    return convex_ ? g : Vec3(-g);
  }

  double rx_, ry_;
  bool convex_;
  Vec3 axis_ = Vec3::UnitY();
  double tube_ = 0.0, centre_circle_ = 0.0;
  Vec3 centre_ = Vec3::Zero();
};

}  // namespace

std::unique_ptr<Surface> make_plane() { return std::make_unique<Plane>(); }
std::unique_ptr<Surface> make_cylinder(double radius_mm, const sdk::Vec3& axis, bool convex) {
  return std::make_unique<Quadric>(radius_mm, axis.normalized(), true, convex);
}
std::unique_ptr<Surface> make_sphere(double radius_mm, bool convex) {
  return std::make_unique<Quadric>(radius_mm, sdk::Vec3::UnitZ(), false, convex);
}
std::unique_ptr<Surface> make_torus(double radius_x_mm, double radius_y_mm, bool convex) {
  return std::make_unique<Torus>(radius_x_mm, radius_y_mm, convex);
}

}  // namespace mint::sim
