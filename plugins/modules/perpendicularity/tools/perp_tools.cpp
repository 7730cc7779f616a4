#include "perp_tools.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace mint::perp_tools {

namespace {
// The search path `mint run` uses: the configuration's plugin_path, then --plugin-path.
core::PluginLoader make_loader(const core::RunConfig& cfg, const std::vector<std::string>& plugin_dirs) {
  std::vector<std::filesystem::path> extra = cfg.plugin_path;
  extra.insert(extra.end(), plugin_dirs.begin(), plugin_dirs.end());
  return core::PluginLoader(core::PluginLoader::default_search_path(extra));
}
sdk::CycleInfo cycle_of(const core::RunConfig& cfg) {
  sdk::CycleInfo c;
  c.period_ns = cfg.cycle.period_ns;
  c.clock = sdk::ClockKind::offline;
  c.seed = cfg.cycle.seed;
  return c;
}
}  // namespace

PerpTools::PerpTools(const std::string& config_file, const std::vector<core::Override>& overrides,
                     const std::string& module_name, const std::vector<std::string>& plugin_dirs)
    : PerpTools(core::load_config(config_file, overrides), module_name, plugin_dirs) {}

PerpTools::PerpTools(const EffectiveConfig& effective, const std::string& module_name,
                     const std::vector<std::string>& plugin_dirs)
    : PerpTools(core::parse_config(effective.text, effective.file), module_name, plugin_dirs) {}

PerpTools::PerpTools(core::RunConfig cfg, const std::string& module_name, const std::vector<std::string>& plugin_dirs)
    : config(std::move(cfg)),
      loader(make_loader(config, plugin_dirs)),
      host(loader, cycle_of(config), core::default_logger()) {
  for (const auto& m : config.modules) {
    if ((module_name.empty() && m.plugin == "perpendicularity") || m.instance == module_name) {
      module = &m;
      break;
    }
  }
  if (!module)
    throw sdk::ConfigError(
        config.file, 0, 0, "modules",
        module_name.empty() ? "no module with plugin: perpendicularity" : "no module named '" + module_name + "'");
  layout = perpendicularity::read_layout(module->params);
  for (const auto& s : layout.sensors) {
    // The same sensor, fed by a fixed source: its declared figures do not depend on the source.
    YAML::Node node = YAML::Clone(*static_cast<const YAML::Node*>(s.params.native()));
    if (!node.IsMap()) node = YAML::Node(YAML::NodeType::Map);
    node["source"] = YAML::Load("{kind: fixed, distance_mm: 100}");
    const sdk::Params p = sdk::Params::wrap(&node, s.params.file(), s.params.path());
    auto sensor = host.create<sdk::DistanceSensor>(s.plugin, module->instance + "." + s.name, p);
    if (!sensor) s.entry.fail("plugin", "'" + s.plugin + "' is not a sensor plugin");
    specs.push_back(sensor->spec());
  }
}

sdk::Owned<sdk::Estimator> PerpTools::make_estimator(const std::string& plugin_override) {
  const sdk::Params entry = module->params.child("estimator");
  const std::string plugin = plugin_override.empty() ? entry.string("plugin") : plugin_override;
  const sdk::Params params = plugin_override.empty() ? entry.child_or_empty("params") : sdk::Params();
  auto est = host.create<sdk::Estimator>(plugin, module->instance + ".estimator", params);
  if (!est) throw std::runtime_error("'" + plugin + "' is not an estimator plugin");
  const auto beams = layout.beams();
  std::string why;
  // As the module does: the drilling point, the layout, the sensors' repeatability.
  if (layout.drill_point_mm)
    if (const auto r = est->set_drill_point(*layout.drill_point_mm, &why); sdk::failed(r))
      throw std::runtime_error("estimator '" + plugin + "' cannot give the normal at drill_point_mm: " +
                               (why.empty() ? std::string(sdk::to_string(r)) : why));
  if (const auto r = est->set_geometry(beams, &why); sdk::failed(r))
    throw std::runtime_error("estimator '" + plugin + "' cannot use the sensor layout of " + config.file + ": " +
                             (why.empty() ? std::string(sdk::to_string(r)) : why));
  std::vector<double> noise;
  for (const auto& spec : specs) noise.push_back(spec.noise_std_mm);
  est->set_noise(noise);
  return est;
}

std::optional<EffectiveConfig> effective_config_of(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "config.yaml");
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  EffectiveConfig e{text.str(), {}};
  try {
    const YAML::Node summary = YAML::LoadFile((run_dir / "summary.json").string());
    if (summary["config"] && summary["config"].IsScalar()) e.file = summary["config"].Scalar();
  } catch (const YAML::Exception&) {
  }
  if (e.file.empty()) e.file = (run_dir / "config.yaml").string();
  return e;
}

std::string run_identity(const std::string& config, const std::vector<std::string>& sets, const std::string& duration) {
  std::error_code ec;
  const auto path = config.empty() ? std::filesystem::path() : std::filesystem::absolute(config, ec);
  std::string s = "config " + (ec ? config : path.lexically_normal().string()) + "\n";
  for (const auto& set : sets) s += "set " + set + "\n";
  if (!duration.empty()) s += "duration " + duration + "\n";
  return s;
}

}  // namespace mint::perp_tools
