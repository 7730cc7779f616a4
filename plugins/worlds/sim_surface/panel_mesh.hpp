#pragma once
// The doubly curved panel mint ships as its CAD-mesh example (configs/meshes/panel_600x400.obj):
// z = x^2 / (2 R_x) + y^2 / (2 R_y) over a W x H rectangle centred on the origin, a regular grid
// split into triangles, each vertex with its exact normal (so the world's truth is not faceted).
// Written as Wavefront OBJ in mm; the same text every time (the test compares it with the file).
#include <ostream>

namespace mint::sim {

struct PanelSpec {
  double width_mm = 600, height_mm = 400;         // along x, along y
  double radius_x_mm = 2000, radius_y_mm = 3000;  // convex: the skin falls away from the tool
  int cells_x = 60, cells_y = 40;                 // 10 mm cells: 4 800 triangles
};

void write_panel_obj(std::ostream& out, const PanelSpec& spec);

}  // namespace mint::sim
