#pragma once
// A real part's surface from its CAD mesh (STL, OBJ or PLY, millimetres, in the surface frame):
// read with assimp, beams cast with Embree (a BVH over the triangles, single-ray queries), the hit
// then refined in double precision on the triangle Embree found, and the normal there
// interpolated from the vertex normals (the file's, or assimp's smooth ones: an STL's facet
// normals are dropped, so the truth is not faceted).
#include "surface.hpp"

#include <mint/sdk/params.hpp>

#include <cstddef>
#include <memory>
#include <string>

namespace mint::sim {

// Throws a ConfigError located at `where`'s `file` key: the path, and what assimp said, or that
// the file holds no triangle.
std::unique_ptr<Surface> load_mesh_surface(const std::string& path, const sdk::Params& where);

// The same, outside a configuration (benchmarks, tests); throws std::runtime_error.
std::unique_ptr<Surface> load_mesh_surface(const std::string& path);

// How many triangles a loaded mesh surface holds (0 for another surface).
std::size_t mesh_triangle_count(const Surface& s) noexcept;

}  // namespace mint::sim
