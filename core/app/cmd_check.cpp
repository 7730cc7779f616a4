// mint check: load and validate a configuration and every plugin it names, without running
// the robot; an offline configuration also gets a short dry run (check_dry_run.hpp).
#include "check_dry_run.hpp"
#include "commands.hpp"

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <iostream>

namespace mint::app {

void add_check_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("check", "validate a configuration and its plugins without running");
  auto o = std::make_shared<ConfigOptions>();
  add_config_options(*cmd, *o);
  auto dry_cycles = std::make_shared<std::uint64_t>(50);
  cmd->add_option("--dry-run-cycles", *dry_cycles,
                  "offline configurations: run this many cycles into a scratch folder and warn when a module "
                  "is in fault on most of them (0: no dry run)")
      ->capture_default_str();
  cmd->callback([&action, o, dry_cycles] {
    action = [o, dry_cycles] {
      cli::SessionTweaks tweaks;
      tweaks.check_only = true;  // a check works while the service runs: no socket is opened
      return with_runtime(*o, tweaks, [&](core::Runtime& rt) {
        for (const auto& line : rt.describe()) fmt::print("{}\n", line);
        const std::string file = rt.config().file;
        const auto warnings = dry_run_warnings(rt, *dry_cycles);
        for (const auto& w : warnings) fmt::print(std::cerr, "mint: warning: {}: {}\n", file, w);
        if (warnings.empty()) fmt::print("ok: {} is valid\n", file);
        else fmt::print("ok: {} is valid, with {} warning(s) above\n", file, warnings.size());
        return kExitOk;
      });
    };
  });
}

}  // namespace mint::app
