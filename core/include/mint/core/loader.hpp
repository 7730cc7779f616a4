#pragma once
// Finds plugin libraries on a search path, checks their info record before any C++ object
// crosses the boundary, and creates plugin objects that keep their library loaded.
//
// Checks, in order, each failing with a message that names the file: the file loads (dlopen
// with RTLD_NOW, so a missing symbol fails here and not in the middle of a cycle), it exports
// `mint_plugin_info`, the ABI version, the info record's size, the kind is a known one, the
// build id equals the host's, the record has a name and factory functions. `find` also checks
// that the file holds the kind and name its file name promises.
//
// Not thread-safe: use it while configuring, from one thread.
#include <mint/sdk/plugin.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace boost::dll {
class shared_library;
}

namespace mint::core {

// One plugin file found on the search path, as `mint plugins` shows it.
struct PluginRecord {
  std::filesystem::path file;
  std::string name, version, summary, sdk_version, build_id;
  sdk::PluginKind kind{};
  std::uint32_t abi_version = 0;
  std::string problem;  // empty = loadable; otherwise why not (the same text LoadError carries)
};

class LoadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A located message ("FILE:LINE:COL: ..." or "--set key=value: ...") with the instance named
// right after the place ("FILE:LINE:COL: perp.S1: ..."), unless it already names it or one of
// its children ("perp.S1" inside "perp").
std::string with_instance(const std::string& located, std::string_view instance);

class PluginLoader {
 public:
  explicit PluginLoader(std::vector<std::filesystem::path> search_path);
  ~PluginLoader();
  PluginLoader(const PluginLoader&) = delete;
  PluginLoader& operator=(const PluginLoader&) = delete;
  PluginLoader(PluginLoader&&) noexcept = default;  // records and created objects stay valid
  PluginLoader& operator=(PluginLoader&&) noexcept = default;

  // <dir of /proc/self/exe>/MINT_PLUGIN_RELATIVE_DIR (for a package's command in
  // <libdir>/mint/tools/<package>/: <libdir>/mint/plugins), then each entry of $MINT_PLUGIN_PATH
  // (':'-separated, empty entries ignored), then `extra`, then the site-wide folder of
  // out-of-tree plugins MINT_SITE_PLUGIN_DIR (/usr/local/lib/mint/plugins); exact duplicates
  // are dropped.
  static std::vector<std::filesystem::path> default_search_path(const std::vector<std::filesystem::path>& extra = {});

  const std::vector<std::filesystem::path>& search_path() const;

  // Every mint_*.so on the path, directory by directory (files sorted by name). When two
  // directories hold the same file name the first wins; later ones are reported with a
  // "shadowed by" problem. Broken files are listed with `problem` set.
  std::vector<PluginRecord> list() const;

  // The file mint_<kind>_<name>.so in the first directory that has it. Throws LoadError.
  const sdk::PluginInfo& find(sdk::PluginKind kind, std::string_view name);

  // Any file (for `mint plugin-check`). Throws LoadError.
  const sdk::PluginInfo& open_file(const std::filesystem::path& file);

  // The file an info record was read from (one this loader returned).
  const std::filesystem::path& file_of(const sdk::PluginInfo& info) const;
  // The other files of the same name on the search path, after the one find() took (a plugin
  // on MINT_PLUGIN_PATH and installed too): found, not used.
  std::vector<std::filesystem::path> unused_copies(const sdk::PluginInfo& info) const;

  // Validates ctx.params against the plugin's schema (every problem of the block: sdk::ConfigError
  // or ConfigErrorList), then calls the factory with the params carrying the schema (absent keys
  // read as its defaults; when ctx.params has no schema attached, the object's deleter keeps the
  // attached copy). Every failure names the place first, then the instance, the message and who:
  //   "<file>:<line>:<col>: <instance>: <key>: <problem> (<kind> '<name>', <library>)"
  // a message without a place of its own (a constructor that threw) is put at the entry's
  // `plugin:` key: "<where>: <instance>: failed to create: <message> (<kind> '<name>', <library>)".
  // A factory failure throws LoadError, one such line per error.
  // The returned object's deleter holds the library: it stays loaded while the object lives,
  // even after this loader is gone.
  sdk::Owned<sdk::Plugin> create(const sdk::PluginInfo& info, const sdk::CreateContext& ctx);

 private:
  struct Entry {
    std::shared_ptr<boost::dll::shared_library> library;  // null when broken
    const sdk::PluginInfo* info = nullptr;
    std::filesystem::path file;
    std::string problem;
  };
  const Entry& open_entry(const std::filesystem::path& file) const;
  const Entry* entry_of(const sdk::PluginInfo& info) const;

  std::vector<std::filesystem::path> search_path_;
  mutable std::map<std::filesystem::path, Entry> cache_;  // by absolute, normalized path
};

// "mint_<kind>_<name>.so"
std::string plugin_file_name(sdk::PluginKind kind, std::string_view name);

}  // namespace mint::core
