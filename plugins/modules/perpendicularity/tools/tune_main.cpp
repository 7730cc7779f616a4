// mint-tune: `mint tune`, a command of the perpendicularity package.
#include "perp_commands.hpp"

#include <mint/cli/extension.hpp>

int main(int argc, char** argv) {
  return mint::cli::extension_main(argc, argv, "tune", mint::perp_tools::add_tune_command);
}
