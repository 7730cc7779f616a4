// From run.csv columns to the metrics of docs/metrics.md.
#include <mint/experiment/run_metrics.hpp>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace mint::experiment {
namespace {

std::optional<double> number_at(const YAML::Node& map, const std::vector<const char*>& keys) {
  if (!map.IsMap()) return std::nullopt;
  for (const char* key : keys) {
    const YAML::Node v = map[key];
    if (v && v.IsScalar()) {
      try {
        return v.as<double>();
      } catch (const YAML::Exception&) {
      }
    }
  }
  return std::nullopt;
}

// The key at the top level, else in any map one level down (e.g. {"cycle": {"overruns": 0}}).
std::optional<double> find_number(const YAML::Node& root, const std::vector<const char*>& keys) {
  if (auto v = number_at(root, keys)) return v;
  if (!root.IsMap()) return std::nullopt;
  for (const auto& kv : root)
    if (auto v = number_at(kv.second, keys)) return v;
  return std::nullopt;
}

double ms(double s) { return s * 1000.0; }

AxisMetrics analyse_axis(const sdk::CsvColumns& run, const ExperimentColumns& columns, const AxisColumns& axis,
                         double tolerance_deg, const std::vector<Hold>& holds, const Tolerances& tol) {
  AxisMetrics m;
  m.tolerance_deg = tolerance_deg;
  const Series target = series_of(run, columns.time, axis.target);
  const Series response = series_of(run, columns.time, axis.response);
  const Series error = axis_error(run, columns.time, axis, &m.error_source);

  if (run.find(axis.target) && run.find(axis.response)) {
    for (const auto& step : detect_steps(target, holds, tol.steps)) {
      const StepResponse r = analyse_step(response, error, step, tolerance_deg);
      ++m.steps;
      if (std::isfinite(r.rise_time_s)) ++m.risen;
      if (std::isfinite(r.settling_time_s)) ++m.settled;
      m.rise_times_ms.push_back(ms(r.rise_time_s));
      m.overshoots_pct.push_back(r.overshoot_pct);
      m.settling_times_ms.push_back(ms(r.settling_time_s));
    }
  }
  m.rise_time_ms_median = median_of(m.rise_times_ms);
  m.rise_time_ms_max = max_of(m.rise_times_ms);
  m.overshoot_pct_median = median_of(m.overshoots_pct);
  m.overshoot_pct_max = max_of(m.overshoots_pct);
  m.settling_time_ms_median = median_of(m.settling_times_ms);
  m.settling_time_ms_max = max_of(m.settling_times_ms);

  double sum_abs = 0.0, max_abs = kNaN;
  std::size_t samples = 0, judged = 0, inside = 0;
  for (const auto& h : holds) {
    const HoldError e = hold_error(error, h, tol.steady_window_s);
    m.hold_errors.push_back(e);
    if (e.samples == 0) continue;
    sum_abs += e.mean_abs * static_cast<double>(e.samples);
    samples += e.samples;
    max_abs = std::isfinite(max_abs) ? std::max(max_abs, e.max_abs) : e.max_abs;
    ++judged;
    if (e.max_abs <= tolerance_deg) ++inside;
  }
  if (samples > 0) {
    m.static_error_mean_deg = sum_abs / static_cast<double>(samples);
    m.static_error_max_deg = max_abs;
    m.within_tolerance_pct = 100.0 * static_cast<double>(inside) / static_cast<double>(judged);
  }
  m.tracking = tracking_error(error);
  m.noise_raw_std_deg = steady_noise_std(series_of(run, columns.time, axis.estimate_raw), holds, tol.steady_window_s);
  m.noise_filtered_std_deg =
      steady_noise_std(series_of(run, columns.time, axis.estimate_filtered), holds, tol.steady_window_s);
  return m;
}

JsonObject pair(double rx, double ry) { return JsonObject().number("rx", rx).number("ry", ry); }

JsonObject optional_number(JsonObject o, const std::string& key, const std::optional<double>& v) {
  if (v) o.number(key, *v);
  else o.null(key);
  return o;
}

}  // namespace

RunSummary read_summary(const std::filesystem::path& file) {
  RunSummary s;
  if (!std::filesystem::exists(file)) return s;
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());  // JSON is read as YAML (flow style)
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                             std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  s.cycles = find_number(root, {"cycles", "ticks"});
  s.overruns = find_number(root, {"overruns", "overrun_count"});
  s.wall_time_s = find_number(root, {"wall_time_s", "wall_s"});
  return s;
}

Series series_of(const sdk::CsvColumns& run, const std::string& time_column, const std::string& column) {
  Series s{run.column(time_column), {}};
  const auto* c = column.empty() ? nullptr : run.find(column);
  s.y = c ? *c : std::vector<double>(s.t.size(), kNaN);
  return s;
}

Series axis_error(const sdk::CsvColumns& run, const std::string& time_column, const AxisColumns& axis,
                  std::string* source) {
  if (!axis.error.empty() && run.find(axis.error)) {
    if (source) *source = axis.error;
    return series_of(run, time_column, axis.error);
  }
  if (source) *source = axis.target + " - " + axis.response;
  return difference(series_of(run, time_column, axis.target), series_of(run, time_column, axis.response));
}

RunMetrics compute_metrics(const sdk::CsvColumns& run, const ExperimentColumns& columns, const Tolerances& tolerances,
                           const RunSummary& summary) {
  RunMetrics m;
  const auto& t = run.column(columns.time);
  m.samples = t.size();
  if (t.size() >= 2) m.duration_s = t.back() - t.front();
  m.summary = summary;

  auto check = [&](const std::string& name) {
    if (!name.empty() && !run.find(name)) m.missing_columns.push_back(name);
  };
  for (const auto& n : columns.plane_abc) check(n);
  for (const auto& n : columns.module_abc) check(n);
  for (const auto* axis : {&columns.rx, &columns.ry}) {
    check(axis->target);
    check(axis->response);
    check(axis->error);
    check(axis->estimate_raw);
    check(axis->estimate_filtered);
  }
  std::sort(m.missing_columns.begin(), m.missing_columns.end());
  m.missing_columns.erase(std::unique(m.missing_columns.begin(), m.missing_columns.end()), m.missing_columns.end());

  // Holds of the whole pattern: any target angle that moves ends a hold (A included).
  std::vector<const std::vector<double>*> targets;
  for (const auto* name :
       {&columns.rx.target, &columns.ry.target, &columns.plane_abc[0], &columns.plane_abc[1], &columns.plane_abc[2]}) {
    const auto* c = run.find(*name);
    if (c && std::find(targets.begin(), targets.end(), c) == targets.end()) targets.push_back(c);
  }
  if (targets.empty()) {
    m.notes.push_back("no target column found: no holds or steps can be detected");
  } else {
    m.hold_list = detect_holds(t, targets, tolerances.steps);
  }
  m.holds = m.hold_list.size();

  m.rx = analyse_axis(run, columns, columns.rx, tolerances.rx_deg, m.hold_list, tolerances);
  m.ry = analyse_axis(run, columns, columns.ry, tolerances.ry_deg, m.hold_list, tolerances);

  std::size_t judged = 0, inside = 0;
  for (std::size_t h = 0; h < m.hold_list.size(); ++h) {
    const auto& ex = m.rx.hold_errors[h];
    const auto& ey = m.ry.hold_errors[h];
    if (ex.samples == 0 || ey.samples == 0) continue;
    ++judged;
    if (ex.max_abs <= tolerances.rx_deg && ey.max_abs <= tolerances.ry_deg) ++inside;
  }
  if (judged > 0) m.within_tolerance_pct = 100.0 * static_cast<double>(inside) / static_cast<double>(judged);

  if (const auto* c = run.find(columns.cycle_us)) {
    m.cycle_us_p50 = percentile_of(*c, 50.0);
    m.cycle_us_p99 = percentile_of(*c, 99.0);
    m.cycle_us_max = max_of(*c);
  }
  if (!m.summary.cycles) m.summary.cycles = static_cast<double>(m.samples);
  if (run.dropped_partial_last_row) m.notes.push_back("run.csv ended with a partial row (dropped)");
  return m;
}

JsonObject metrics_json(const RunMetrics& m) {
  JsonObject o;
  o.text("schema", "mint.metrics/1");
  o.integer("samples", static_cast<std::int64_t>(m.samples));
  o.number("duration_s", m.duration_s);
  o.integer("holds", static_cast<std::int64_t>(m.holds));
  o.object("tolerance_deg", pair(m.rx.tolerance_deg, m.ry.tolerance_deg));
  JsonObject steps;
  for (const auto& [name, a] : {std::pair{"rx", &m.rx}, std::pair{"ry", &m.ry}}) {
    steps.object(name, JsonObject()
                           .integer("steps", static_cast<std::int64_t>(a->steps))
                           .integer("risen", static_cast<std::int64_t>(a->risen))
                           .integer("settled", static_cast<std::int64_t>(a->settled)));
  }
  o.object("steps", steps);
  o.object("rise_time_ms", pair(m.rx.rise_time_ms_median, m.ry.rise_time_ms_median));
  o.object("rise_time_ms_max", pair(m.rx.rise_time_ms_max, m.ry.rise_time_ms_max));
  o.object("overshoot_pct", pair(m.rx.overshoot_pct_median, m.ry.overshoot_pct_median));
  o.object("overshoot_pct_max", pair(m.rx.overshoot_pct_max, m.ry.overshoot_pct_max));
  o.object("settling_time_ms", pair(m.rx.settling_time_ms_median, m.ry.settling_time_ms_median));
  o.object("settling_time_ms_max", pair(m.rx.settling_time_ms_max, m.ry.settling_time_ms_max));
  JsonObject stat, noise, track, within_axis, source;
  for (const auto& [name, a] : {std::pair{"rx", &m.rx}, std::pair{"ry", &m.ry}}) {
    stat.object(name, JsonObject().number("mean", a->static_error_mean_deg).number("max", a->static_error_max_deg));
    noise.object(name, JsonObject().number("raw", a->noise_raw_std_deg).number("filtered", a->noise_filtered_std_deg));
    track.object(name, JsonObject()
                           .number("mean", a->tracking.mean)
                           .number("rms", a->tracking.rms)
                           .number("max_abs", a->tracking.max_abs));
    within_axis.number(name, a->within_tolerance_pct);
    source.text(name, a->error_source);
  }
  o.object("static_error_deg", stat);
  o.object("noise_std_deg", noise);
  o.object("tracking_error_deg", track);
  o.object("error_source", source);
  o.number("within_tolerance_pct", m.within_tolerance_pct);
  o.object("within_tolerance_pct_axis", within_axis);
  o = optional_number(o, "cycles", m.summary.cycles);
  o = optional_number(o, "overruns", m.summary.overruns);
  o = optional_number(o, "wall_time_s", m.summary.wall_time_s);
  o.object("cycle_us",
           JsonObject().number("p50", m.cycle_us_p50).number("p99", m.cycle_us_p99).number("max", m.cycle_us_max));
  o.texts("missing_columns", m.missing_columns);
  o.texts("notes", m.notes);
  return o;
}

ExperimentColumns perpendicularity_columns(const std::string& perp, const std::string& world) {
  ExperimentColumns c;
  // The truth is the world's, written in its report frame named after the module (report_frames).
  const std::string frame = world + "." + perp;
  c.plane_abc = {world + ".plane_a_deg", world + ".plane_b_deg", world + ".plane_c_deg"};
  c.module_abc = {frame + ".a_deg", frame + ".b_deg", frame + ".c_deg"};
  // Module x is turned by KUKA C, module y by B (the module is square to the plane at the origin).
  c.rx = {world + ".pattern_c_deg", frame + ".c_deg", frame + ".true_rx_deg", perp + ".raw_theta_rx_deg",
          perp + ".theta_rx_deg"};
  c.ry = {world + ".pattern_b_deg", frame + ".b_deg", frame + ".true_ry_deg", perp + ".raw_theta_ry_deg",
          perp + ".theta_ry_deg"};
  c.cycle_us = "core.cycle_us";
  return c;
}

}  // namespace mint::experiment
