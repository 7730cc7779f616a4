#pragma once
// Commands that plugin packages bring, the way git and cargo do it: `mint NAME ARGS...` that is
// not built in runs the program `mint-NAME ARGS...`, looked up
//   1. in the `tools` folder beside or inside each plugin directory, one folder a package:
//      <libdir>/mint/plugins  ->  <libdir>/mint/tools/<package>/mint-NAME   (installed, build tree)
//      $MINT_PLUGIN_PATH/DIR  ->  DIR/tools/<package>/mint-NAME          (an out-of-tree build)
//      then
//   2. on PATH (package shown as "PATH").
// The program gets MINT=<this mint program> in its environment. A one-line mint-NAME.summary
// beside the program is what `mint help` shows (written by mint_add_extension()).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mint::app {

struct Extension {
  std::string name;     // the command: mint <name>
  std::string package;  // the folder it was found in under tools/, or "PATH"
  std::filesystem::path program;
  std::string summary;  // from mint-<name>.summary, may be empty
};

// The folders searched, in order (each tools/<package>/ folder, then PATH's folders).
std::vector<std::filesystem::path> extension_search_dirs();

// Every extension found, first of each name wins, sorted by name.
std::vector<Extension> find_extensions();
std::optional<Extension> find_extension(const std::string& name);

// Replaces this process with the extension (argv[0] becomes its path). Returns only on failure,
// with the exit status to use after the message on stderr.
int exec_extension(const Extension& e, int argc, char** argv);

}  // namespace mint::app
