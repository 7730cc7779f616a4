#pragma once
// The perpendicularity package's commands. Each is a program of its own (mint-<name>, main in
// <name>_main.cpp) that `mint <name>` runs; each file registers one CLI11 subcommand, so the
// help and errors read as a built-in's.
#include <mint/cli/options.hpp>
#include <mint/cli/session.hpp>

namespace mint::perp_tools {

using namespace mint::cli;  // exit codes, ConfigOptions, with_runtime ... shared with `mint`

// Each registers its subcommand on a `mint` app (the signature of cli::RegisterCommand).
using AddCommand = void(CLI::App& app, Action& action);
AddCommand add_experiment_command, add_compare_command, add_budget_command;
AddCommand add_estimate_command, add_calibrate_command, add_replay_command, add_tune_command;
AddCommand add_holes_command;

}  // namespace mint::perp_tools
