#include "panel_mesh.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <cmath>

namespace mint::sim {

void write_panel_obj(std::ostream& out, const PanelSpec& s) {
  fmt::print(out, "# mint's doubly curved example panel: z = x^2/(2*{}) + y^2/(2*{}), {} x {} mm, {} x {} cells, mm\n",
             s.radius_x_mm, s.radius_y_mm, s.width_mm, s.height_mm, s.cells_x, s.cells_y);
  fmt::print(out, "# made by mint-make-panel-mesh (plugins/worlds/sim_surface/tools); vertex normals exact\n");
  for (int j = 0; j <= s.cells_y; ++j)
    for (int i = 0; i <= s.cells_x; ++i) {
      const double x = -s.width_mm / 2 + s.width_mm * i / s.cells_x;
      const double y = -s.height_mm / 2 + s.height_mm * j / s.cells_y;
      fmt::print(out, "v {:.9g} {:.9g} {:.9g}\n", x, y, x * x / (2 * s.radius_x_mm) + y * y / (2 * s.radius_y_mm));
    }
  for (int j = 0; j <= s.cells_y; ++j)
    for (int i = 0; i <= s.cells_x; ++i) {
      const double x = -s.width_mm / 2 + s.width_mm * i / s.cells_x;
      const double y = -s.height_mm / 2 + s.height_mm * j / s.cells_y;
      const double gx = x / s.radius_x_mm, gy = y / s.radius_y_mm, len = std::sqrt(1 + gx * gx + gy * gy);
      fmt::print(out, "vn {:.12g} {:.12g} {:.12g}\n", -gx / len, -gy / len, 1 / len);
    }
  const int row = s.cells_x + 1;
  for (int j = 0; j < s.cells_y; ++j)
    for (int i = 0; i < s.cells_x; ++i) {
      const int a = j * row + i + 1, b = a + 1, c = a + row, d = c + 1;  // OBJ counts from 1
      fmt::print(out, "f {0}//{0} {1}//{1} {3}//{3}\nf {0}//{0} {3}//{3} {2}//{2}\n", a, b, c, d);
    }
}

}  // namespace mint::sim
