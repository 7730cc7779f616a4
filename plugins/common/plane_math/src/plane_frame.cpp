#include <mint/plane_math/plane_frame.hpp>

#include <cmath>
#include <limits>

namespace mint::plane_math {

double triangle_condition(const sdk::Vec3& a, const sdk::Vec3& b, const sdk::Vec3& c) {
  const sdk::Vec3 ab = b - a, ac = c - a, bc = c - b;
  const double twice_area = ab.cross(ac).norm();
  const double sum_sq = ab.squaredNorm() + ac.squaredNorm() + bc.squaredNorm();
  if (!(twice_area > 0.0)) return std::numeric_limits<double>::infinity();
  return sum_sq / (2.0 * std::sqrt(3.0) * twice_area);
}

bool frame_from_three_points(const sdk::Vec3& a, const sdk::Vec3& b, const sdk::Vec3& c, const sdk::Vec3& away,
                             PlaneFrame& out) {
  const sdk::Vec3 ab = b - a, ac = c - a;
  const sdk::Vec3 cross = ab.cross(ac);
  const double len_ab = ab.norm(), len_cross = cross.norm();
  if (!std::isfinite(len_cross) || !(len_ab > 0.0) || !(len_cross > 1e-12 * len_ab * ac.norm())) return false;
  const sdk::Vec3 x = ab / len_ab;
  sdk::Vec3 z = cross / len_cross;
  // With S2 on S's +x and S3 on +y the cross product already points along the beams; for other
  // sensor orders it points back into the module. The plane's z must point away from the module
  // (docs/conventions.md §Plane frame), so then z and y are both negated: the frame stays right
  // handed, x stays AB.
  out.flipped = z.dot(away) < 0.0;
  if (out.flipped) z = -z;
  out.R.col(0) = x;
  out.R.col(1) = z.cross(x);
  out.R.col(2) = z;
  return true;
}

bool frame_from_normal(const sdk::Vec3& n, const sdk::Vec3& a, const sdk::Vec3& b, PlaneFrame& out) {
  const sdk::Vec3 ab = b - a;
  const sdk::Vec3 in_plane = ab - ab.dot(n) * n;
  const double len = in_plane.norm();
  if (!std::isfinite(len) || !(len > 1e-9 * ab.norm())) return false;
  const sdk::Vec3 x = in_plane / len;
  out.flipped = false;
  out.R.col(0) = x;
  out.R.col(1) = n.cross(x);
  out.R.col(2) = n;
  return true;
}

}  // namespace mint::plane_math
