#pragma once
// The `mint` program's built-in commands: the generic ones (run, check, plugins, plugin-check,
// new-plugin, rt-check, status, view, help). Each file adds one subcommand to the CLI and runs it. Any other command is
// an extension shipped by a plugin package (extensions.hpp).
#include <mint/cli/options.hpp>
#include <mint/cli/session.hpp>

namespace mint::app {

using namespace mint::cli;  // exit codes, ConfigOptions, with_runtime ... shared with extensions

void add_plugins_command(CLI::App& app, Action& action);
void add_check_command(CLI::App& app, Action& action);
void add_run_command(CLI::App& app, Action& action);
void add_plugin_check_command(CLI::App& app, Action& action);
void add_new_plugin_command(CLI::App& app, Action& action);
void add_rt_check_command(CLI::App& app, Action& action);
void add_status_command(CLI::App& app, Action& action);
void add_help_command(CLI::App& app, Action& action);
void add_view_command(CLI::App& app, Action& action);  // mint view RUN_DIR (docs/live.md)

}  // namespace mint::app
