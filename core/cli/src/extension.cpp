#include <mint/cli/extension.hpp>

#include <mint/core/version.hpp>

#include <string>
#include <vector>

namespace mint::cli {

int extension_main(int argc, char** argv, const char* name, RegisterCommand register_command) {
  CLI::App app{"mint"};
  app.name("mint");
  app.require_subcommand(1);
  app.set_version_flag("--version", core::version_string());
  Action action;
  register_command(app, action);
  // `mint-NAME ARGS` parses as `mint NAME ARGS`; `mint NAME ARGS` execs `mint-NAME ARGS`.
  std::vector<std::string> args;
  for (int i = argc - 1; i >= 1; --i) args.emplace_back(argv[i]);  // CLI11 takes them reversed
  args.emplace_back(name);
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    return exit_on_parse_error(app, e);
  }
  return action ? action() : kExitFailure;
}

}  // namespace mint::cli
