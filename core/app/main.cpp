// mint: the command line. The built-in commands live in one file each (cmd_*.cpp); any other
// command is an extension a plugin package ships (extensions.hpp).
#include "commands.hpp"
#include "extensions.hpp"

#include <mint/core/version.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

namespace {

// `mint NAME ...` where NAME is neither a built-in nor an option: an extension, or an error that
// says where extensions were looked for.
int run_extension(const std::vector<std::string>& built_ins, int argc, char** argv) {
  const std::string name = argv[1];
  if (auto e = mint::app::find_extension(name)) return mint::app::exec_extension(*e, argc, argv);
  fmt::print(std::cerr, "mint: error: '{}' is not a mint command: not built in ({}) and no program mint-{} in\n", name,
             fmt::join(built_ins, ", "), name);
  for (const auto& dir : mint::app::extension_search_dirs()) fmt::print(std::cerr, "  {}\n", dir.string());
  fmt::print(std::cerr, "`mint help` lists the commands found.\n");
  return mint::app::kExitConfigError;
}

int run_mint(int argc, char** argv) {
  CLI::App app{"mint: closes the loop between an industrial robot and the measuring modules on its end-effector"};
  app.require_subcommand(1);
  app.set_version_flag("--version", mint::core::version_string());
  app.footer("Plugin packages add commands of their own: `mint help` lists them.");
  mint::app::Action action;
  mint::app::add_plugins_command(app, action);
  mint::app::add_check_command(app, action);
  mint::app::add_run_command(app, action);
  mint::app::add_plugin_check_command(app, action);
  mint::app::add_new_plugin_command(app, action);
  mint::app::add_rt_check_command(app, action);
  mint::app::add_status_command(app, action);
  mint::app::add_view_command(app, action);
  mint::app::add_help_command(app, action);
  if (argc >= 2 && argv[1][0] != '-') {
    std::vector<std::string> built_ins;
    for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
      built_ins.push_back(sub->get_name());
    if (std::find(built_ins.begin(), built_ins.end(), argv[1]) == built_ins.end())
      return run_extension(built_ins, argc, argv);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return mint::cli::exit_on_parse_error(app, e);
  }
  return action ? action() : mint::app::kExitFailure;
}

}  // namespace

int main(int argc, char** argv) {
  // A command reports its own errors; what escapes one (out of memory, a bug) still ends with a
  // message and the failure exit code, never with std::terminate's abort.
  // (C stdio here: nothing in a handler may throw again.)
  try {
    return run_mint(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mint: error: %s\n", e.what());
  } catch (...) {
    std::fputs("mint: error: unknown exception\n", stderr);
  }
  return mint::app::kExitFailure;
}
