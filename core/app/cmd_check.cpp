// mint check: load and validate a configuration and every plugin it names, without running.
#include "commands.hpp"

#include <fmt/core.h>

namespace mint::app {

void add_check_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("check", "validate a configuration and its plugins without running");
  auto o = std::make_shared<ConfigOptions>();
  add_config_options(*cmd, *o);
  cmd->callback([&action, o] {
    action = [o] {
      return with_runtime(*o, {}, [](core::Runtime& rt) {
        for (const auto& line : rt.describe()) fmt::print("{}\n", line);
        fmt::print("ok: {} is valid\n", rt.config().file);
        return kExitOk;
      });
    };
  });
}

}  // namespace mint::app
