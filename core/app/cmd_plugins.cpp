// mint plugins: every plugin found on the search path, with kind, version, ABI and file.
#include "commands.hpp"

#include <mint/core/loader.hpp>

#include <fmt/core.h>

#include <algorithm>

namespace mint::app {

namespace {
void print_schema(const sdk::PluginInfo& info) {
  fmt::print("### {} `{}` {}\n\n{}\n\n", sdk::to_string(info.kind), info.name, info.version, info.summary);
  if (info.param_count == 0) {
    fmt::print("No parameters.\n\n");
    return;
  }
  fmt::print("| key | type | required | default | unit | range | meaning |\n|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < info.param_count; ++i) {
    const sdk::ParamSpec& p = info.params[i];
    std::string range;
    if ((p.type == sdk::ParamType::number || p.type == sdk::ParamType::integer ||
         p.type == sdk::ParamType::number_list) &&
        (p.min > -1e299 || p.max < 1e299))
      range = fmt::format("{:g} to {:g}", p.min, p.max);
    std::string help = p.help ? p.help : "";
    for (auto& c : help)
      if (c == '|') c = '/';
    std::string default_value = p.default_value ? fmt::format("`{}`", p.default_value) : "";
    for (auto& c : default_value)
      if (c == '|') c = '/';
    fmt::print("| `{}` | {} | {} | {} | {} | {} | {} |\n", p.key, sdk::to_string(p.type), p.required ? "yes" : "no",
               default_value, p.unit ? p.unit : "", range, help);
  }
  fmt::print("\n");
}
}  // namespace

namespace {
bool is_shadowed(const core::PluginRecord& r) { return r.problem.find(": shadowed by ") != std::string::npos; }

// The list: a plugin found twice says which file is used and which is not.
int print_list(const core::PluginLoader& loader, const std::vector<core::PluginRecord>& records) {
  fmt::print("{:<12} {:<20} {:<9} {:<4} {}\n", "KIND", "NAME", "VERSION", "ABI", "FILE");
  for (const auto& r : records) {
    const char* label = r.problem.empty() ? sdk::to_string(r.kind) : (is_shadowed(r) ? "(not used)" : "(broken)");
    fmt::print("{:<12} {:<20} {:<9} {:<4} {}\n", label, r.name.empty() ? "?" : r.name, r.version, r.abi_version,
               r.file.string());
    if (is_shadowed(r)) {
      fmt::print("    not used: {} (the first on the search path is used)\n",
                 r.problem.substr(r.problem.find("shadowed by ")));
      continue;
    }
    if (!r.problem.empty()) fmt::print("    problem: {}\n", r.problem);
    else if (!r.summary.empty()) fmt::print("    {}\n", r.summary);
    for (const auto& other : records)
      if (is_shadowed(other) && other.file.filename() == r.file.filename() && r.problem.empty())
        fmt::print("    used; also found, not used: {}\n", other.file.string());
  }
  fmt::print("\nsearched:\n");
  for (const auto& d : loader.search_path()) fmt::print("  {}\n", d.string());
  return kExitOk;
}

// --schema [NAME]: every plugin's parameters, or those of the plugins named NAME.
int print_schemas(core::PluginLoader& loader, const std::vector<core::PluginRecord>& records, const std::string& name) {
  bool any = false;
  for (const auto& r : records) {
    if (!r.problem.empty() || (!name.empty() && r.name != name)) continue;
    print_schema(loader.open_file(r.file));
    any = true;
  }
  if (!any && !name.empty()) {
    fmt::print(stderr,
               "mint: error: plugins --schema {}: no plugin of that name on the search path (mint plugins "
               "lists them)\n",
               name);
    return kExitConfigError;
  }
  return kExitOk;
}
}  // namespace

void add_plugins_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("plugins", "list the plugins found on the search path");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto schema = std::make_shared<std::string>();
  cmd->add_option("--plugin-path", *dirs, "extra plugin directory (repeatable)")->type_name("DIR");
  auto* schema_opt = cmd->add_option("--schema", *schema,
                                     "print the parameters (markdown, as docs/configuration.md has them) of every "
                                     "plugin, or of the plugin NAME")
                         ->type_name("[NAME]")
                         ->expected(0, 1);
  cmd->callback([&action, dirs, schema, schema_opt] {
    const bool schemas = schema_opt->count() > 0;
    action = [dirs, schema, schemas] {
      std::vector<std::filesystem::path> extra(dirs->begin(), dirs->end());
      core::PluginLoader loader(core::PluginLoader::default_search_path(extra));
      auto records = loader.list();
      std::stable_sort(records.begin(), records.end(), [](const auto& a, const auto& b) {
        return std::tie(a.kind, a.name) < std::tie(b.kind, b.name);
      });
      return schemas ? print_schemas(loader, records, *schema) : print_list(loader, records);
    };
  });
}

}  // namespace mint::app
