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

void add_plugins_command(CLI::App& app, Action& action) {
  auto* cmd = app.add_subcommand("plugins", "list the plugins found on the search path");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto schema = std::make_shared<bool>(false);
  cmd->add_option("--plugin-path", *dirs, "extra plugin directory (repeatable)")->type_name("DIR");
  cmd->add_flag("--schema", *schema, "print every plugin's parameters (markdown), as docs/configuration.md has them");
  cmd->callback([&action, dirs, schema] {
    action = [dirs, schema] {
      std::vector<std::filesystem::path> extra(dirs->begin(), dirs->end());
      core::PluginLoader loader(core::PluginLoader::default_search_path(extra));
      auto records = loader.list();
      std::sort(records.begin(), records.end(),
                [](const auto& a, const auto& b) { return std::tie(a.kind, a.name) < std::tie(b.kind, b.name); });
      if (*schema) {
        for (const auto& r : records) {
          if (!r.problem.empty()) continue;
          const sdk::PluginInfo& info = loader.open_file(r.file);
          print_schema(info);
        }
        return kExitOk;
      }
      fmt::print("{:<12} {:<20} {:<9} {:<4} {}\n", "KIND", "NAME", "VERSION", "ABI", "FILE");
      for (const auto& r : records) {
        fmt::print("{:<12} {:<20} {:<9} {:<4} {}\n", r.problem.empty() ? sdk::to_string(r.kind) : "(broken)",
                   r.name.empty() ? "?" : r.name, r.version, r.abi_version, r.file.string());
        if (!r.problem.empty()) fmt::print("    problem: {}\n", r.problem);
        else if (!r.summary.empty()) fmt::print("    {}\n", r.summary);
      }
      fmt::print("\nsearched:\n");
      for (const auto& d : loader.search_path()) fmt::print("  {}\n", d.string());
      return kExitOk;
    };
  });
}

}  // namespace mint::app
