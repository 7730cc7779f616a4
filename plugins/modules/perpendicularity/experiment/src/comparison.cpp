#include <mint/experiment/comparison.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <ostream>
#include <sstream>

namespace mint::experiment {
namespace fs = std::filesystem;
namespace {

void flatten(const YAML::Node& node, const std::string& prefix, FlatMetrics& out) {
  if (node.IsMap()) {
    for (const auto& kv : node)
      flatten(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(), out);
    return;
  }
  if (node.IsNull()) {
    out.emplace_back(prefix, kNaN);
    return;
  }
  if (!node.IsScalar() || node.Tag() == "!") return;  // lists, and quoted strings ("!" tag)
  double v = 0.0;
  if (YAML::convert<double>::decode(node, v)) out.emplace_back(prefix, v);
}

std::string format(double v) {
  if (!std::isfinite(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const double* lookup(const FlatMetrics& m, const std::string& key) {
  for (const auto& [k, v] : m)
    if (k == key) return &v;
  return nullptr;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

FlatMetrics flatten_metrics_json(const std::string& json_text, const std::string& file_name) {
  FlatMetrics out;
  try {
    flatten(YAML::Load(json_text), "", out);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                             std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  return out;
}

const std::vector<std::string>& headline_metric_keys() {
  static const std::vector<std::string> keys = {"rise_time_ms.rx",
                                                "rise_time_ms.ry",
                                                "overshoot_pct.rx",
                                                "overshoot_pct.ry",
                                                "settling_time_ms.rx",
                                                "settling_time_ms.ry",
                                                "static_error_deg.rx.mean",
                                                "static_error_deg.rx.max",
                                                "static_error_deg.ry.mean",
                                                "static_error_deg.ry.max",
                                                "tracking_error_deg.rx.mean",
                                                "tracking_error_deg.ry.mean",
                                                "tracking_error_deg.rx.rms",
                                                "tracking_error_deg.ry.rms",
                                                "noise_std_deg.rx.raw",
                                                "noise_std_deg.rx.filtered",
                                                "noise_std_deg.ry.raw",
                                                "noise_std_deg.ry.filtered",
                                                "within_tolerance_pct",
                                                "cycles",
                                                "overruns",
                                                "wall_time_s"};
  return keys;
}

std::string comparison_markdown(const std::vector<std::pair<std::string, FlatMetrics>>& runs) {
  std::string out = "| metric |";
  for (const auto& r : runs) out += " " + r.first + " |";
  out += "\n|---|";
  for (std::size_t i = 0; i < runs.size(); ++i) out += "---:|";
  out += "\n";
  for (const auto& key : headline_metric_keys()) {
    out += "| " + key + " |";
    for (const auto& r : runs) {
      const double* v = lookup(r.second, key);
      const std::string s = v ? format(*v) : "";
      out += " " + (s.empty() ? std::string("n/a") : s) + " |";
    }
    out += "\n";
  }
  return out;
}

std::string comparison_csv(const std::vector<std::pair<std::string, FlatMetrics>>& runs) {
  std::vector<std::string> keys;
  for (const auto& r : runs)
    for (const auto& kv : r.second)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  std::string out = "run";
  for (const auto& k : keys) out += "," + k;
  out += "\n";
  for (const auto& r : runs) {
    std::string name = r.first;
    std::replace(name.begin(), name.end(), ',', ';');
    out += name;
    for (const auto& k : keys) {
      const double* v = lookup(r.second, k);
      out += "," + (v ? format(*v) : std::string());
    }
    out += "\n";
  }
  return out;
}

int write_comparison(const std::vector<std::pair<std::string, fs::path>>& runs, const fs::path& out,
                     const ComparisonOptions& options, std::ostream& log, std::ostream& err) {
  if (runs.empty()) {
    err << "compare: no runs given\n";
    return 1;
  }
  std::vector<std::pair<std::string, FlatMetrics>> flat;
  std::vector<sdk::CsvColumns> tables;
  std::vector<std::string> names;
  try {
    for (const auto& [name, dir] : runs) {
      const fs::path metrics = dir / "metrics.json";
      const fs::path csv = dir / "run.csv";
      const bool have_csv = fs::exists(csv);
      tables.push_back(have_csv ? sdk::read_csv_columns(csv) : sdk::CsvColumns{});
      if (fs::exists(metrics)) {
        flat.emplace_back(name, flatten_metrics_json(read_text(metrics), metrics.string()));
      } else if (have_csv) {
        const auto m =
            compute_metrics(tables.back(), options.columns, options.tolerances, read_summary(dir / "summary.json"));
        flat.emplace_back(name, flatten_metrics_json(metrics_json(m).dump(), "<computed>"));
      } else {
        err << "compare: " << dir.string() << " has neither metrics.json nor run.csv\n";
        return 1;
      }
      names.push_back(name);
    }
  } catch (const std::exception& e) {
    err << "compare: " << e.what() << "\n";
    return 1;
  }
  fs::create_directories(out);
  std::ofstream(out / "comparison.md") << "# Comparison\n\n" << comparison_markdown(flat);
  std::ofstream(out / "comparison.csv") << comparison_csv(flat);
  log << "wrote " << (out / "comparison.md").string() << " and comparison.csv\n";

  // Overlays: the tracking error of each axis, then any requested channel.
  auto overlay = [&](const std::string& label, const std::string& figure,
                     const std::function<Series(const sdk::CsvColumns&)>& pick) {
    std::vector<Series> series;
    std::vector<std::string> used;
    for (std::size_t i = 0; i < tables.size(); ++i) {
      if (!tables[i].find(options.columns.time)) continue;
      Series s = pick(tables[i]);
      if (std::none_of(s.y.begin(), s.y.end(), [](double v) { return std::isfinite(v); })) continue;
      series.push_back(std::move(s));
      used.push_back(names[i]);
    }
    if (series.empty()) {
      log << "overlay " << figure << " skipped: no run has data for it\n";
      return;
    }
    const auto r = plot_overlay(used, series, label, figure, out / "plots", options.plot);
    for (const auto& msg : r.messages) log << msg << "\n";
  };
  const auto& c = options.columns;
  overlay("θ_{Rx} tracking error (°)", "overlay_error_rx",
          [&](const sdk::CsvColumns& t) { return axis_error(t, c.time, c.rx); });
  overlay("θ_{Ry} tracking error (°)", "overlay_error_ry",
          [&](const sdk::CsvColumns& t) { return axis_error(t, c.time, c.ry); });
  for (std::size_t i = 0; i < options.overlay_channels.size(); ++i) {
    const auto& ch = options.overlay_channels[i];
    overlay(ch, "overlay_channel_" + std::to_string(i + 1),
            [&](const sdk::CsvColumns& t) { return series_of(t, c.time, ch); });
  }
  return 0;
}

}  // namespace mint::experiment
