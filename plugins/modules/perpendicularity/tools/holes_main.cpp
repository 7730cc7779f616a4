// mint-holes: `mint holes`, a command of the perpendicularity package.
#include "perp_commands.hpp"

#include <mint/cli/extension.hpp>

int main(int argc, char** argv) {
  return mint::cli::extension_main(argc, argv, "holes", mint::perp_tools::add_holes_command);
}
