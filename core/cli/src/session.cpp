#include <mint/cli/session.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <iostream>

namespace mint::cli {

std::optional<sdk::ClockKind> parse_clock(const std::string& name) {
  if (name == "offline") return sdk::ClockKind::offline;
  if (name == "realtime") return sdk::ClockKind::realtime;
  if (name == "robot") return sdk::ClockKind::robot;
  return std::nullopt;
}

int reporting_errors(const std::function<int()>& body) {
  try {
    return body();
  } catch (const sdk::ConfigError& e) {
    fmt::print(std::cerr, "mint: error: {}\n", e.what());
    return kExitConfigError;
  } catch (const core::LoadError& e) {
    fmt::print(std::cerr, "mint: error: {}\n", e.what());
    return kExitConfigError;
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "mint: error: {}\n", e.what());
    return kExitFailure;
  }
}

int with_runtime(const ConfigOptions& o, const SessionTweaks& tweaks, const std::function<int(core::Runtime&)>& body) {
  std::vector<core::Override> overrides;
  return reporting_errors([&]() -> int {
    for (const auto& s : o.sets) overrides.push_back(core::parse_override(s));
    if (tweaks.clock) overrides.push_back({"cycle.clock", core::to_string(*tweaks.clock)});
    core::RunConfig cfg = core::load_config(o.config, overrides);
    std::vector<std::filesystem::path> extra = cfg.plugin_path;
    extra.insert(extra.end(), o.plugin_dirs.begin(), o.plugin_dirs.end());
    core::PluginLoader loader(core::PluginLoader::default_search_path(extra));
    core::Runtime runtime(std::move(cfg), loader);
    return body(runtime);
  });
}

}  // namespace mint::cli
