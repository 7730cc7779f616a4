#pragma once
// The target surfaces of the simulated world, in their own frame (the surface frame): the surface
// passes through the origin, where its normal is +z, pointing away from the module and into the
// part (docs/conventions.md); the module looks at it from z < 0. The world places this frame in
// BASE (origin pose, pattern) and casts beams into it.
//
//   plane       z = 0
//   cylinder    radius R about an axis a in the tangent plane (a . z = 0); convex: its centre line
//               passes through (0, 0, +R) (a fuselage seen from outside: the skin falls away from
//               the tool); concave: through (0, 0, -R)
//   sphere      radius R, centre (0, 0, +R) convex, (0, 0, -R) concave
//   torus       two principal radii at the origin, R1 along x and R2 along y (the larger is the
//               ring, the smaller the tube): a doubly curved skin (a nose, a wing's leading edge)
//
// Intersections are exact: closed-form roots for plane, cylinder and sphere; for the torus a
// conservative march on its exact distance function, then Newton steps to 1e-12 mm.
#include <mint/sdk/types.hpp>

#include <memory>
#include <string>

namespace mint::sim {

// Where a ray meets the surface: the distance along the (unit) ray and the unit normal there,
// into the part. distance_mm is NaN when the ray misses the skin, starts inside the part or
// points away from it.
struct SurfaceHit {
  double distance_mm = sdk::kNaN;
  sdk::Vec3 normal = sdk::Vec3::UnitZ();
  bool hit() const noexcept { return distance_mm == distance_mm; }
};

// The principal curvatures at the surface frame's origin (1/mm; positive: convex, the skin falls
// away from the tool) and the direction of the first, in the surface frame's tangent plane.
// Unknown (a mesh): NaN curvatures.
struct OriginCurvature {
  double k1_per_mm = 0.0;
  double k2_per_mm = 0.0;
  sdk::Vec3 dir1 = sdk::Vec3::UnitX();
};

class Surface {
 public:
  virtual ~Surface() = default;
  // The ray o + s d (d unit, both in the surface frame), s >= 0. Never allocates.
  virtual SurfaceHit cast(const sdk::Vec3& o, const sdk::Vec3& d) const noexcept = 0;
  virtual OriginCurvature curvature_at_origin() const noexcept = 0;
  // One line for logs and reports: "cylinder R 2000 mm, axis (0, 1, 0), convex".
  virtual std::string describe() const = 0;
};

std::unique_ptr<Surface> make_plane();
// axis: unit, in the tangent plane (a . z = 0); radius_mm > 0.
std::unique_ptr<Surface> make_cylinder(double radius_mm, const sdk::Vec3& axis, bool convex);
std::unique_ptr<Surface> make_sphere(double radius_mm, bool convex);
// radius_x_mm, radius_y_mm > 0: the principal radii at the origin along x and y.
std::unique_ptr<Surface> make_torus(double radius_x_mm, double radius_y_mm, bool convex);

}  // namespace mint::sim
