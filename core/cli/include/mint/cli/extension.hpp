#pragma once
// The entry point of an extension program: `mint NAME ARGS...` runs `mint-NAME ARGS...`
// (docs/writing-a-plugin.md "Commands of your own"). An extension that registers its command as
// a CLI11 subcommand of a `mint` app gets the same help layout and error messages as a built-in:
//
//   int main(int argc, char** argv) {
//     return mint::cli::extension_main(argc, argv, "stats", add_stats_command);
//   }
#include <mint/cli/options.hpp>

namespace mint::cli {

using RegisterCommand = void (*)(CLI::App& app, Action& action);

// Parses `argv` as `mint <name> argv[1..]` with the one subcommand `register_command` adds, then
// runs its action. Returns the process exit status.
int extension_main(int argc, char** argv, const char* name, RegisterCommand register_command);

}  // namespace mint::cli
