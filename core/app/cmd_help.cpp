// mint help [COMMAND]: the built-in commands and the extensions found, with their packages;
// `mint help NAME` shows one command's help (an extension's own --help).
#include "commands.hpp"
#include "extensions.hpp"

#include <fmt/core.h>

#include <unistd.h>

namespace mint::app {

namespace {

int print_overview(const CLI::App& app) {
  fmt::print("{}\n\nusage: mint COMMAND [ARGS...]   (mint COMMAND --help for its options)\n\nbuilt-in commands:\n",
             app.get_description());
  for (const auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    fmt::print("  {:<14} {}\n", sub->get_name(), sub->get_description());
  const auto extensions = find_extensions();
  if (extensions.empty()) {
    fmt::print("\nno extension commands found (programs mint-NAME in <libdir>/mint/tools/<package>/ or on PATH)\n");
    return kExitOk;
  }
  fmt::print("\ncommands of plugin packages:\n");
  for (const auto& e : extensions)
    fmt::print("  {:<14} {}  [{}: {}]\n", e.name, e.summary.empty() ? "(no summary)" : e.summary, e.package,
               e.program.string());
  return kExitOk;
}

}  // namespace

void add_help_command(CLI::App& app, Action& action) {
  auto command = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("help", "list every command, built in or brought by a plugin package");
  cmd->add_option("command", *command, "show this command's help");
  cmd->callback([&app, &action, command] {
    action = [&app, command]() -> int {
      if (command->empty()) return print_overview(app);
      for (auto* sub : app.get_subcommands([](const CLI::App*) { return true; }))
        if (sub->get_name() == *command) {
          fmt::print("{}", sub->help());
          return kExitOk;
        }
      if (auto e = find_extension(*command)) {
        char name[] = "mint", help[] = "--help";
        char* argv[] = {name, command->data(), help, nullptr};
        return exec_extension(*e, 3, argv);
      }
      fmt::print(stderr, "mint: error: no command '{}' (mint help lists them)\n", *command);
      return kExitConfigError;
    };
  });
}

}  // namespace mint::app
