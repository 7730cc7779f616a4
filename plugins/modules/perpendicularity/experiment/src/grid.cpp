#include <mint/experiment/grid.hpp>

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <string_view>

namespace mint::experiment {
namespace {

std::vector<std::string> path_components(const std::string& key) {
  std::vector<std::string> out;
  std::string cur;
  bool in_index = false;
  for (const char c : key) {
    if (c == '[') in_index = true;
    else if (c == ']') in_index = false;
    else if (in_index) continue;
    else if (c == '.') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

// The label of `key` from its last `depth` meaningful components ("params" and a final "plugin"
// carry no meaning of their own).
std::string label_of(const std::string& key, std::size_t depth) {
  std::vector<std::string> parts = path_components(key);
  if (parts.size() > 1 && parts.back() == "plugin") parts.pop_back();
  std::vector<std::string> kept;
  for (auto it = parts.rbegin(); it != parts.rend() && kept.size() < depth; ++it)
    if (*it != "params" || it == parts.rbegin()) kept.insert(kept.begin(), *it);
  std::string out;
  for (const auto& k : kept) out += (out.empty() ? "" : ".") + k;
  return out.empty() ? key : out;
}

std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << node;
  return e.c_str();
}

}  // namespace

std::string file_safe(std::string s) {
  for (auto& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '=' || c == '+'))
      c = '_';
  return s;
}

SweepAxis parse_sweep(const std::string& text) {
  auto fail = [&](std::size_t column, const std::string& why) {
    throw std::invalid_argument("--sweep " + text + ": column " + std::to_string(column) + ": " + why);
  };
  const auto eq = text.find('=');
  if (eq == std::string::npos) fail(text.size() + 1, "expected key.path=v1,v2,...");
  if (eq == 0) fail(1, "empty key path before '='");
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  const std::string values = text.substr(eq + 1);
  YAML::Node list;
  try {
    list = YAML::Load("[" + values + "]");
  } catch (const YAML::Exception& e) {
    // The mark counts from the '[' added in front of the values.
    fail(eq + 1 + static_cast<std::size_t>(std::max(e.mark.column, 1)), "not a YAML value list: " + e.msg);
  }
  if (!list.IsSequence() || list.size() == 0) fail(eq + 2, "no value after '='");
  for (const auto& v : list) {
    if (v.IsNull()) fail(eq + 2, "an empty value (two commas in a row, or a comma at the end)");
    axis.values.push_back(flow_text(v));
    std::string name;  // "[0.5, 1.5]" -> "0.5_1.5", "{gain: 1}" -> "gain_1"
    for (const char c : axis.values.back())
      if (std::string_view(" []{}\"'").find(c) == std::string_view::npos) name += c;
    axis.names.push_back(file_safe(name));
  }
  axis.label = label_of(axis.key, 1);
  return axis;
}

void apply_value_labels(std::vector<SweepAxis>& axes, const std::vector<std::string>& labels) {
  for (const auto& text : labels) {
    const auto eq = text.rfind('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--label " + text + ": expected VALUE=NAME");
    const std::string value = text.substr(0, eq), name = file_safe(text.substr(eq + 1));
    if (name.empty()) throw std::invalid_argument("--label " + text + ": empty NAME after '='");
    // The value as YAML reads it, so "[0.5,1.5]" matches the sweep's "[0.5, 1.5]".
    std::string canonical = value;
    try {
      const YAML::Node n = YAML::Load("[" + value + "]");
      if (n.IsSequence() && n.size() == 1) canonical = flow_text(n[0]);
    } catch (const YAML::Exception&) {
    }
    bool found = false;
    for (auto& a : axes)
      for (std::size_t i = 0; i < a.values.size(); ++i)
        if (a.values[i] == canonical || a.values[i] == value || a.names[i] == value) {
          a.names[i] = name;
          found = true;
        }
    if (!found) throw std::invalid_argument("--label " + text + ": no --sweep value '" + value + "'");
  }
}

void set_sweep_labels(std::vector<SweepAxis>& axes) {
  for (auto& a : axes) a.label = label_of(a.key, 1);
  for (std::size_t depth = 2; depth < 16; ++depth) {
    bool clash = false;
    for (std::size_t i = 0; i < axes.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (axes[i].label == axes[j].label) {
          clash = true;
          axes[i].label = label_of(axes[i].key, depth);
          axes[j].label = label_of(axes[j].key, depth);
        }
    if (!clash) break;
  }
  for (auto& a : axes) a.label = file_safe(a.label);
}

std::vector<Variant> expand_grid(const std::vector<std::string>& configs, const std::vector<SweepAxis>& axes,
                                 const std::vector<std::string>& common_sets) {
  std::vector<Variant> out;
  std::size_t combos = 1;
  for (const auto& a : axes) combos *= a.values.size();
  for (const auto& config : configs) {
    const std::string stem = file_safe(std::filesystem::path(config).stem().string());
    for (std::size_t c = 0; c < combos; ++c) {
      Variant v{configs.size() > 1 || axes.empty() ? stem : "", config, common_sets, {}};
      // Mixed radix, the last axis fastest.
      std::size_t rest = c, stride = combos;
      for (const auto& a : axes) {
        stride /= a.values.size();
        const std::size_t i = rest / stride;
        rest %= stride;
        v.sets.push_back(a.key + "=" + a.values[i]);
        v.coordinates.emplace_back(a.label, a.names[i]);
        v.name += (v.name.empty() ? "" : "+") + a.label + "=" + a.names[i];
      }
      out.push_back(std::move(v));
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (out[i].name == out[j].name) out[i].name += "_" + std::to_string(i);
  return out;
}

std::vector<std::uint64_t> replicate_seeds(std::uint64_t base, std::size_t n) {
  std::vector<std::uint64_t> s;
  for (std::size_t r = 0; r < n; ++r) s.push_back(base + r);
  return s;
}

}  // namespace mint::experiment
