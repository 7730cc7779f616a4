#include "surface_block.hpp"

#include "mesh_surface.hpp"

#include <cmath>
#include <string>

namespace mint::sim {

namespace {

double read_radius(const sdk::Params& s) {
  if (!s.has("radius_mm")) s.fail("", "a " + s.string("type") + " needs radius_mm (mm, > 0)");
  const double r = s.number("radius_mm");
  if (!(r > 0.0) || !std::isfinite(r)) s.fail("radius_mm", "expected a radius > 0 mm, got " + std::to_string(r));
  return r;
}

bool read_convex(const sdk::Params& s) { return s.has("convex") ? s.boolean("convex") : true; }

// x, y, or [ux, uy, uz] in the tangent plane at the origin (uz = 0), any length but zero.
sdk::Vec3 read_axis(const sdk::Params& s) {
  if (!s.has("axis")) s.fail("", "a cylinder needs axis: x, y or [ux, uy, 0] (in the surface frame)");
  const sdk::Params a = s.child("axis");
  if (a.is_scalar()) {
    const std::size_t i = s.choice("axis", {"x", "y"});
    return i == 0 ? sdk::Vec3::UnitX() : sdk::Vec3::UnitY();
  }
  const auto v = s.numbers<3>("axis");
  const sdk::Vec3 u(v[0], v[1], v[2]);
  if (!u.allFinite() || u.norm() < 1e-9) s.fail("axis", "expected a direction of non-zero length");
  if (std::abs(u.normalized().z()) > 1e-9)
    s.fail("axis", "the cylinder's axis must lie in the tangent plane at the origin: its z component must be 0");
  return u.normalized();
}

}  // namespace

std::unique_ptr<Surface> read_surface_block(const sdk::Params& s) {
  if (!s.is_map()) s.fail("", "expected { type: plane | cylinder | sphere | torus | mesh, ... }");
  const std::size_t type = s.choice("type", {"plane", "cylinder", "sphere", "torus", "mesh"});
  switch (type) {
    case 0: s.reject_unknown_keys({"type"}); return make_plane();
    case 1:
      s.reject_unknown_keys({"type", "radius_mm", "axis", "convex"});
      return make_cylinder(read_radius(s), read_axis(s), read_convex(s));
    case 2: s.reject_unknown_keys({"type", "radius_mm", "convex"}); return make_sphere(read_radius(s), read_convex(s));
    case 3: {
      s.reject_unknown_keys({"type", "radius_mm", "convex"});
      if (!s.has("radius_mm")) s.fail("", "a torus needs radius_mm: [R_along_x, R_along_y] (mm, each > 0)");
      const auto r = s.numbers<2>("radius_mm");
      if (!(r[0] > 0.0 && r[1] > 0.0) || !std::isfinite(r[0]) || !std::isfinite(r[1]))
        s.fail("radius_mm", "expected two radii > 0 mm");
      return make_torus(r[0], r[1], read_convex(s));
    }
    default:
      s.reject_unknown_keys({"type", "file"});
      if (!s.has("file")) s.fail("", "a mesh needs file: (STL, OBJ or PLY, in mm, relative to the config)");
      return load_mesh_surface(s.file_path("file"), s);
  }
}

}  // namespace mint::sim
