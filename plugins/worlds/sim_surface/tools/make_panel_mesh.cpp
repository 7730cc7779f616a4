// mint-make-panel-mesh [FILE]: writes the example panel mesh (panel_mesh.hpp) to FILE or stdout.
#include "panel_mesh.hpp"

#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  if (argc > 2) {
    std::cerr << "usage: mint-make-panel-mesh [FILE]\n";
    return 2;
  }
  if (argc == 1) {
    mint::sim::write_panel_obj(std::cout, {});
    return 0;
  }
  std::ofstream out(argv[1]);
  mint::sim::write_panel_obj(out, {});
  if (!out) {
    std::cerr << "mint-make-panel-mesh: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
