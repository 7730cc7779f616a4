#pragma once
// The `surface:` block of the sim_surface world:
//   { type: plane }
//   { type: cylinder, radius_mm: R, axis: x | y | [ux, uy, 0], convex: true }
//   { type: sphere, radius_mm: R, convex: true }
//   { type: torus, radius_mm: [R_along_x, R_along_y], convex: true }
//   { type: mesh, file: part.obj }            # STL, OBJ or PLY, in mm, in the surface frame
// Every problem is a ConfigError located at its key (a radius <= 0, an axis off the tangent plane,
// a mesh that does not load or holds no triangle).
#include "surface.hpp"

#include <mint/sdk/params.hpp>

#include <memory>

namespace mint::sim {

std::unique_ptr<Surface> read_surface_block(const sdk::Params& surface);

}  // namespace mint::sim
