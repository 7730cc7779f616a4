#pragma once
// What the perpendicularity tools (`mint estimate`, `mint budget`) need from a configuration:
// the module's layout, its sensors' declared figures, and an estimator, created without a cycle.
#include <mint/core/config.hpp>
#include <mint/core/plugin_host.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/sensor.hpp>

#include "layout.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mint::perp_tools {

struct PerpTools {
  core::RunConfig config;
  core::PluginLoader loader;
  core::PluginHost host;
  const core::PluginEntry* module = nullptr;
  perpendicularity::Layout layout;
  std::vector<sdk::SensorSpec> specs;  // one per sensor, from the sensor plugins themselves

  // Loads the config, finds the perpendicularity module (`module_name`, or the first module
  // whose plugin is "perpendicularity"), reads its layout and creates each sensor with a fixed
  // source to read its spec. Throws sdk::ConfigError / core::LoadError.
  PerpTools(const std::string& config_file, const std::vector<core::Override>& overrides,
            const std::string& module_name);

  // The module's estimator (or `plugin_override`), with the layout's geometry set. Throws
  // std::runtime_error when the estimator refuses the layout, naming why.
  sdk::Owned<sdk::Estimator> make_estimator(const std::string& plugin_override);
};

}  // namespace mint::perp_tools
