#pragma once
// What the perpendicularity tools (`mint estimate`, `mint budget`) need from a configuration:
// the module's layout, its sensors' declared figures, and an estimator, created without a cycle.
#include <mint/core/config.hpp>
#include <mint/core/plugin_host.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/sensor.hpp>

#include "layout.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mint::perp_tools {

// A run directory's effective configuration (config.yaml, written by the runtime: the file with
// its --set overrides) and the file it came from (summary.json "config"; relative file names in
// the configuration are relative to that file's directory). nullopt when the run has none.
struct EffectiveConfig {
  std::string text;  // config.yaml
  std::string file;  // the configuration file the run was started with
};
struct PerpTools {
  core::RunConfig config;
  core::PluginLoader loader;
  core::PluginHost host;
  const core::PluginEntry* module = nullptr;
  perpendicularity::Layout layout;
  std::vector<sdk::SensorSpec> specs;  // one per sensor, from the sensor plugins themselves

  // Loads the config, finds the perpendicularity module (`module_name`, or the first module
  // whose plugin is "perpendicularity"), reads its layout and creates each sensor with a fixed
  // source to read its spec. Plugins are searched in the configuration's plugin_path, then
  // `plugin_dirs` (--plugin-path), then the default path. Throws sdk::ConfigError / core::LoadError.
  PerpTools(const std::string& config_file, const std::vector<core::Override>& overrides,
            const std::string& module_name, const std::vector<std::string>& plugin_dirs = {});
  // The same from a run's effective configuration (see effective_config_of).
  PerpTools(const EffectiveConfig& effective, const std::string& module_name,
            const std::vector<std::string>& plugin_dirs = {});
  PerpTools(core::RunConfig config, const std::string& module_name, const std::vector<std::string>& plugin_dirs = {});

  // The module's estimator (or `plugin_override`), with the layout's geometry set. Throws
  // std::runtime_error when the estimator refuses the layout, naming why.
  sdk::Owned<sdk::Estimator> make_estimator(const std::string& plugin_override);
};

std::optional<EffectiveConfig> effective_config_of(const std::filesystem::path& run_dir);

// What identifies a `mint experiment --metrics-only` run for `mint compare`'s resume: the
// configuration, the overrides and the duration, one a line (written to DIR/command.txt).
std::string run_identity(const std::string& config, const std::vector<std::string>& sets, const std::string& duration);

}  // namespace mint::perp_tools
