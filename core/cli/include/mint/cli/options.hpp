#pragma once
// What every mint command line shares: exit codes, the configuration options (CONFIG, --set,
// --plugin-path) and durations. Used by the `mint` program and by the extension programs that
// plugin packages ship (`mint NAME` runs a package's program mint-NAME).
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace mint::cli {

// Exit codes shared by all commands.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;      // the run or check failed
inline constexpr int kExitConfigError = 2;  // the configuration, a plugin or the command line is wrong
inline constexpr int kExitFaultyRun = 3;    // the run completed with a module in fault on most ticks

// A command line CLI11 refused: its message printed (help and --version too), and the exit code
// mint promises (0 for --help and --version, kExitConfigError otherwise) instead of CLI11's own
// codes (105, 106, ...).
inline int exit_on_parse_error(const CLI::App& app, const CLI::ParseError& e) {
  return app.exit(e) == 0 ? kExitOk : kExitConfigError;
}

// A subcommand's action, set when it is registered and run after parsing.
using Action = std::function<int()>;

struct ConfigOptions {
  std::string config;
  std::vector<std::string> sets;         // --set key.path=value
  std::vector<std::string> plugin_dirs;  // --plugin-path DIR
};
void add_config_options(CLI::App& cmd, ConfigOptions& o);

// "10s", "500ms", "2min", "1.5h" or plain seconds → seconds; throws CLI::ValidationError.
double parse_duration_s(const std::string& text);
CLI::Validator duration_validator();

}  // namespace mint::cli
