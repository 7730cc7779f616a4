#include <mint/core/config.hpp>

#include <mint/core/arbitration.hpp>

#include <mint/sdk/geometry.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace mint::core {

namespace {

using sdk::ConfigError;
using sdk::Params;

[[noreturn]] void override_error(const Override& o, const std::string& problem) {
  throw ConfigError("--set", 0, 0, o.path, problem);
}

// One step of a key path: a map key, or a list index.
struct PathStep {
  std::string key;
  long index = -1;
};

std::vector<PathStep> split_path(const Override& o) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  const std::string& p = o.path;
  while (i < p.size()) {
    if (p[i] == '.') {
      ++i;
      continue;
    }
    if (p[i] == '[') {
      const auto close = p.find(']', i);
      if (close == std::string::npos) override_error(o, "unclosed '[' in the key path");
      const std::string digits = p.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        override_error(o, "list index '" + digits + "' is not a number");
      steps.push_back({"", std::stol(digits)});
      i = close + 1;
      continue;
    }
    const auto end = p.find_first_of(".[", i);
    steps.push_back({p.substr(i, end == std::string::npos ? std::string::npos : end - i), -1});
    i = end == std::string::npos ? p.size() : end;
  }
  if (steps.empty()) override_error(o, "empty key path");
  return steps;
}

void apply_override(const YAML::Node& root, const Override& o) {  // a node is a handle: edits reach the tree
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    override_error(o, "value '" + o.value + "' is not valid YAML: " + e.msg);
  }
  const auto steps = split_path(o);
  YAML::Node node = root;
  std::string walked;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const bool last = s + 1 == steps.size();
    const PathStep& st = steps[s];
    if (st.index >= 0) {
      if (!node.IsSequence()) override_error(o, "'" + walked + "' is not a list");
      if (static_cast<std::size_t>(st.index) >= node.size())
        override_error(o, "'" + walked + "' has " + std::to_string(node.size()) + " entries, no [" +
                              std::to_string(st.index) + "]");
      walked += "[" + std::to_string(st.index) + "]";
      if (last) {
        node[static_cast<std::size_t>(st.index)] = value;
        return;
      }
      node.reset(node[static_cast<std::size_t>(st.index)]);
    } else {
      if (!node.IsMap() && !node.IsNull()) override_error(o, "'" + walked + "' is not a map");
      walked += (walked.empty() ? "" : ".") + st.key;
      if (last) {
        node[st.key] = value;
        return;
      }
      if (!node[st.key]) node[st.key] = YAML::Node(YAML::NodeType::Map);
      node.reset(node[st.key]);
    }
  }
}

PluginEntry read_entry(const Params& e, const std::string& default_instance,
                       const std::vector<std::string_view>& extra_keys = {}) {
  if (!e.is_map()) e.fail("", "expected a map with at least `plugin:`");
  std::vector<std::string_view> allowed{"name", "plugin", "params"};
  allowed.insert(allowed.end(), extra_keys.begin(), extra_keys.end());
  e.reject_unknown_keys(allowed);
  PluginEntry out;
  out.plugin = e.string("plugin");
  if (out.plugin.empty()) e.fail("plugin", "plugin name is empty");
  out.instance = e.string_or("name", default_instance);
  for (char c : out.instance)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      e.fail("name", "instance names may use letters, digits, '_' and '-' only (got '" + out.instance + "')");
  out.params = e.child_or_empty("params");
  if (!out.params.is_map() && !out.params.is_null()) out.params.fail("", "expected a map of parameters");
  out.entry = e;
  return out;
}

// `on_fault:` and `budget_us:` of a module entry.
void read_supervision(const Params& e, PluginEntry& m) {
  const std::string policy = e.string_or("on_fault", "hold");
  if (policy == "hold") m.on_fault = FaultPolicy::hold;
  else if (policy == "deactivate") m.on_fault = FaultPolicy::deactivate;
  else if (policy == "stop") m.on_fault = FaultPolicy::stop;
  else e.fail("on_fault", "expected hold, deactivate or stop, got '" + policy + "'");
  if (e.has("budget_us")) m.budget_ns = static_cast<std::int64_t>(e.number_in("budget_us", 1.0, 1e6) * 1e3);
}

RunConfig build(const Params& root, const std::string& file) {
  RunConfig cfg;
  cfg.file = file;
  cfg.root = root;
  if (!root.is_map()) root.fail("", "expected a map at the top level");
  root.reject_unknown_keys(
      {"mint", "description", "cycle", "limits", "world", "robot", "modules", "record", "plugin_path"});
  const auto version = root.integer("mint");
  if (version != kConfigSchemaVersion)
    root.fail("mint", "schema version " + std::to_string(version) + " is not supported (this mint reads " +
                          std::to_string(kConfigSchemaVersion) + ")");

  // cycle
  const Params cycle = root.child_or_empty("cycle");
  cycle.reject_unknown_keys({"period_ms", "clock", "seed", "robot_timeout_ms", "watchdog_ms", "realtime",
                             "stop_after_cycles", "stop_after_s"});
  const double period_ms = cycle.has("period_ms") ? cycle.number_in("period_ms", 0.5, 1000.0) : 12.0;
  cfg.cycle.period_ns = static_cast<std::int64_t>(std::llround(period_ms * 1e6));
  const std::string clock = cycle.string_or("clock", "offline");
  if (clock == "offline") cfg.cycle.clock = sdk::ClockKind::offline;
  else if (clock == "realtime") cfg.cycle.clock = sdk::ClockKind::realtime;
  else if (clock == "robot") cfg.cycle.clock = sdk::ClockKind::robot;
  else cycle.fail("clock", "expected realtime, robot or offline, got '" + clock + "'");
  const auto seed = cycle.integer_or("seed", 1);
  if (seed < 0) cycle.fail("seed", "the seed must not be negative");
  cfg.cycle.seed = static_cast<std::uint64_t>(seed);
  const double robot_timeout_ms =
      cycle.has("robot_timeout_ms") ? cycle.number_in("robot_timeout_ms", 1.0, 60'000.0) : 100.0 * period_ms;
  cfg.cycle.robot_timeout_ns = static_cast<std::int64_t>(robot_timeout_ms * 1e6);
  // Default: 1.5 periods on a real clock (the watchdog polls every sixth of that, so a stall is
  // seen within two cycles); 1 s of wall time offline, where ticks are not paced.
  const double watchdog_ms = cycle.has("watchdog_ms") ? cycle.number_in("watchdog_ms", 1.0, 60'000.0)
                             : cfg.cycle.clock == sdk::ClockKind::offline ? 1000.0
                                                                          : 1.5 * period_ms;
  cfg.cycle.watchdog_ns = static_cast<std::int64_t>(watchdog_ms * 1e6);
  const Params rt = cycle.child_or_empty("realtime");
  rt.reject_unknown_keys({"priority", "cpu", "lock_memory"});
  cfg.cycle.realtime.priority = static_cast<int>(rt.integer_or("priority", 0));
  if (cfg.cycle.realtime.priority < 0 || cfg.cycle.realtime.priority > 99)
    rt.fail("priority", "SCHED_FIFO priority must be in [0, 99] (0 = leave the scheduler alone)");
  cfg.cycle.realtime.cpu = static_cast<int>(rt.integer_or("cpu", -1));
  cfg.cycle.realtime.lock_memory = rt.boolean_or("lock_memory", false);
  if (cycle.has("stop_after_cycles")) {
    const auto n = cycle.integer("stop_after_cycles");
    if (n < 1) cycle.fail("stop_after_cycles", "expected at least 1 cycle");
    cfg.cycle.stop_after_cycles = static_cast<std::uint64_t>(n);
  }
  if (cycle.has("stop_after_s")) cfg.cycle.stop_after_s = cycle.number_in("stop_after_s", 1e-3, 1e9);

  // limits: all six required
  const Params limits = root.child("limits");
  limits.reject_unknown_keys({"max_step_rotation_deg", "max_step_translation_mm", "max_total_rotation_deg",
                              "max_total_translation_mm", "max_step_change_rotation_deg",
                              "max_step_change_translation_mm"});
  cfg.limits.max_step_rotation_rad = sdk::deg2rad(limits.number_in("max_step_rotation_deg", 0.0, 10.0));
  cfg.limits.max_step_translation_mm = limits.number_in("max_step_translation_mm", 0.0, 100.0);
  cfg.limits.max_total_rotation_rad = sdk::deg2rad(limits.number_in("max_total_rotation_deg", 0.0, 180.0));
  cfg.limits.max_total_translation_mm = limits.number_in("max_total_translation_mm", 0.0, 10'000.0);
  cfg.limits.max_step_change_rotation_rad = sdk::deg2rad(limits.number_in("max_step_change_rotation_deg", 0.0, 20.0));
  cfg.limits.max_step_change_translation_mm = limits.number_in("max_step_change_translation_mm", 0.0, 200.0);

  cfg.robot = read_entry(root.child("robot"), "robot");

  std::set<std::string> instances{cfg.robot.instance, "core"};
  // world: optional; created before the robot, the sensors and the modules (docs/simulation.md).
  if (root.has("world")) {
    const Params w = root.child("world");
    cfg.world = read_entry(w, "world");
    if (!instances.insert(cfg.world->instance).second)
      w.fail(w.has("name") ? "name" : "plugin", "instance name '" + cfg.world->instance +
                                                    "' is the robot's or the core's; give the world another `name:`");
  }
  if (root.has("modules")) {
    const auto mods = root.list("modules");
    for (std::size_t i = 0; i < mods.size(); ++i) {
      PluginEntry m = read_entry(mods[i], mods[i].is_map() ? mods[i].string_or("plugin", "module") : "module",
                                 {"on_fault", "budget_us", "claims"});
      read_supervision(mods[i], m);
      m.claims = read_claims(mods[i]);
      if (!instances.insert(m.instance).second)
        mods[i].fail(mods[i].has("name") ? "name" : "plugin",
                     "instance name '" + m.instance + "' is used twice; give each module a distinct `name:`");
      cfg.modules.push_back(std::move(m));
    }
  }

  const Params record = root.child_or_empty("record");
  record.reject_unknown_keys({"dir", "root", "keep", "max_bytes"});
  if (record.has("dir")) cfg.record_dir = record.file_path("dir");
  if (record.has("root")) {
    if (record.has("dir"))
      record.fail("root", "record.dir (one fixed folder) and record.root (a new folder per run) exclude each other");
    cfg.record_root = record.file_path("root");
  }
  if (record.has("keep")) {
    if (!record.has("root")) record.fail("keep", "record.keep rotates the run folders under record.root; set root");
    const std::int64_t keep = record.integer("keep");
    if (keep < 1) record.fail("keep", "keep at least the newest run (1), got " + std::to_string(keep));
    cfg.record_keep = static_cast<std::size_t>(keep);
  }
  if (record.has("max_bytes")) {
    const std::string text = record.string("max_bytes");
    const auto bytes = parse_byte_size(text);
    if (!bytes || *bytes == 0)
      record.fail("max_bytes", "expected a size in bytes such as 500000000, 500MB or 2GiB, got '" + text + "'");
    cfg.record_max_bytes = *bytes;
  }

  if (root.has("plugin_path")) {
    const Params pp = root.child("plugin_path");
    if (!pp.is_list()) pp.fail("", "expected a list of directories");
    for (std::size_t i = 0; i < pp.size(); ++i) {
      const Params e = pp.at(i);
      const std::filesystem::path p(e.as_string());
      cfg.plugin_path.push_back(p.is_absolute() ? p
                                                : (std::filesystem::path(file).parent_path() / p).lexically_normal());
    }
  }
  return cfg;
}

}  // namespace

const char* to_string(FaultPolicy p) noexcept {
  switch (p) {
    case FaultPolicy::hold: return "hold";
    case FaultPolicy::deactivate: return "deactivate";
    case FaultPolicy::stop: return "stop";
  }
  return "unknown";
}

const char* to_string(sdk::ClockKind c) noexcept {
  switch (c) {
    case sdk::ClockKind::realtime: return "realtime";
    case sdk::ClockKind::robot: return "robot";
    case sdk::ClockKind::offline: return "offline";
  }
  return "unknown";
}

std::optional<std::uint64_t> parse_byte_size(std::string_view text) {
  std::size_t i = 0;
  std::uint64_t n = 0;
  bool digits = false;
  while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
    const std::uint64_t d = static_cast<std::uint64_t>(text[i] - '0');
    if (n > (~0ull - d) / 10) return std::nullopt;
    n = n * 10 + d;
    digits = true;
    ++i;
  }
  if (!digits) return std::nullopt;
  while (i < text.size() && text[i] == ' ') ++i;
  std::string_view unit = text.substr(i);
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.remove_suffix(1);
  std::uint64_t factor = 1;
  if (!unit.empty()) {
    const bool binary = unit.size() == 2 && unit[1] == 'i';
    if (unit.size() != 1 && !binary) return std::nullopt;
    const std::uint64_t base = binary ? 1024 : 1000;
    int power = 0;
    switch (unit[0]) {
      case 'k':
      case 'K': power = 1; break;
      case 'M': power = 2; break;
      case 'G': power = 3; break;
      case 'T': power = 4; break;
      default: return std::nullopt;
    }
    for (int p = 0; p < power; ++p) factor *= base;
  }
  if (n > ~0ull / factor) return std::nullopt;
  return n * factor;
}

Override parse_override(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw ConfigError("--set", 0, 0, text, "expected key.path=value");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

RunConfig parse_config(const std::string& yaml_text, const std::string& file_name,
                       const std::vector<Override>& overrides) {
  Params root = Params::parse(yaml_text, file_name);
  if (!overrides.empty()) {
    YAML::Node node = *static_cast<const YAML::Node*>(root.native());
    std::vector<std::pair<std::string, std::string>> given;  // key path as Params names it, value
    for (const auto& o : overrides) {
      apply_override(node, o);
      std::string path;
      for (const PathStep& st : split_path(o))
        path += st.index >= 0 ? "[" + std::to_string(st.index) + "]" : (path.empty() ? "" : ".") + st.key;
      given.emplace_back(std::move(path), o.value);
    }
    // The last --set of a path wins, so it is the one an error names.
    std::reverse(given.begin(), given.end());
    root = Params::wrap(&node, file_name, "").with_overrides(std::move(given));
  }
  return build(root, file_name);
}

RunConfig load_config(const std::string& file, const std::vector<Override>& overrides) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file, 0, 0, "", "cannot open the configuration file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_config(ss.str(), file, overrides);
}

}  // namespace mint::core
