// mint replay: re-estimate a recorded run with another estimator (same recorded distances).
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/experiment/run_metrics.hpp>
#include <mint/sdk/csv.hpp>
#include <mint/sdk/geometry.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

namespace mint::perp_tools {

namespace {

struct ReplayArgs {
  std::string csv;
  std::string config;  // default: the config named in the run's summary.json
  std::string estimator;
  std::string module;
  std::string distances = "filtered";  // filtered | raw
  std::string out;
  std::vector<std::string> plugin_dirs;  // --plugin-path
};

// An estimate's error against the world's truth (the simulated world writes the true tilt in the
// module frame): rms and max |estimate - truth| over the rows where both are finite.
struct EstimateError {
  double rms = 0, max_abs = 0;
  std::size_t n = 0;
  void add(double estimate, double truth) {
    if (!std::isfinite(estimate) || !std::isfinite(truth)) return;
    const double e = estimate - truth;
    rms += e * e;
    max_abs = std::max(max_abs, std::abs(e));
    ++n;
  }
  std::string text() const {
    return n == 0 ? std::string("n/a")
                  : fmt::format("rms {:.6f} deg, max {:.6f} deg", std::sqrt(rms / static_cast<double>(n)), max_abs);
  }
};

std::string config_of_run(const std::filesystem::path& csv) {
  const auto summary = csv.parent_path() / "summary.json";
  std::ifstream in(summary);
  if (!in) return {};
  try {
    const auto j = nlohmann::json::parse(in);
    return j.value("config", std::string());
  } catch (const std::exception&) {
    return {};
  }
}

int run_replay(const ReplayArgs& a) {
  return reporting_errors([&]() -> int {
    // The run's effective configuration (its --set overrides included), else the file it names.
    const auto eff = a.config.empty() ? effective_config_of(std::filesystem::path(a.csv).parent_path()) : std::nullopt;
    const std::string config = a.config.empty() ? config_of_run(a.csv) : a.config;
    if (config.empty() && !eff)
      throw std::runtime_error("no --config given and no config named in " +
                               (std::filesystem::path(a.csv).parent_path() / "summary.json").string());
    PerpTools tools = eff ? PerpTools(*eff, a.module, a.plugin_dirs) : PerpTools(config, {}, a.module, a.plugin_dirs);
    auto est = tools.make_estimator(a.estimator);
    const std::string est_name =
        a.estimator.empty() ? tools.module->params.child("estimator").string("plugin") : a.estimator;
    if (a.distances != "filtered" && a.distances != "raw")
      throw std::runtime_error("--distances must be filtered or raw, got '" + a.distances + "'");
    const auto table = sdk::read_csv_columns(a.csv);
    const std::string& perp = tools.module->instance;
    std::vector<const std::vector<double>*> cols;
    for (const auto& s : tools.layout.sensors)
      cols.push_back(&table.column(perp + "." + s.name + (a.distances == "raw" ? ".raw_mm" : ".filtered_mm")));
    const auto& time = table.column("time_s");
    const std::string prefix = a.distances == "raw" ? perp + ".raw_" : perp + ".";
    const auto* rec_rx = table.find(prefix + "theta_rx_deg");
    const auto* rec_ry = table.find(prefix + "theta_ry_deg");

    const std::filesystem::path out = a.out.empty()
                                          ? std::filesystem::path(a.csv).parent_path() / ("replay_" + est_name + ".csv")
                                          : std::filesystem::path(a.out);
    std::ofstream o(out);
    if (!o) throw std::runtime_error("cannot write " + out.string());
    o << "time_s," << est_name << ".theta_rx_deg," << est_name << ".theta_ry_deg," << est_name << ".quality\n";
    std::vector<double> d(cols.size());
    std::size_t estimated = 0, failed = 0;
    double max_drx = 0, max_dry = 0;
    const std::string world = tools.config.world ? tools.config.world->instance : "world";
    const auto truth_columns = experiment::perpendicularity_columns(perp, world);
    const auto* true_rx = table.find(truth_columns.rx.error);
    const auto* true_ry = table.find(truth_columns.ry.error);
    EstimateError replayed_rx, replayed_ry, recorded_rx, recorded_ry;
    for (std::size_t r = 0; r < table.rows(); ++r) {
      bool ok = true;
      for (std::size_t i = 0; i < cols.size(); ++i) {
        d[i] = (*cols[i])[r];
        ok = ok && std::isfinite(d[i]);
      }
      sdk::PlaneEstimate e;
      if (ok) ok = sdk::succeeded(est->estimate(d, e)) && e.valid;
      if (!ok) {
        ++failed;
        o << time[r] << ",,,\n";
        continue;
      }
      ++estimated;
      const double rx = sdk::rad2deg(e.theta_rx_rad), ry = sdk::rad2deg(e.theta_ry_rad);
      o << time[r] << ',' << rx << ',' << ry << ',' << e.quality << '\n';
      if (rec_rx && std::isfinite((*rec_rx)[r])) max_drx = std::max(max_drx, std::abs(rx - (*rec_rx)[r]));
      if (rec_ry && std::isfinite((*rec_ry)[r])) max_dry = std::max(max_dry, std::abs(ry - (*rec_ry)[r]));
      if (true_rx && true_ry) {
        replayed_rx.add(rx, (*true_rx)[r]);
        replayed_ry.add(ry, (*true_ry)[r]);
        if (rec_rx) recorded_rx.add((*rec_rx)[r], (*true_rx)[r]);
        if (rec_ry) recorded_ry.add((*rec_ry)[r], (*true_ry)[r]);
      }
    }
    fmt::print("{}: {} rows re-estimated with {} on the {} distances, {} without an estimate\n", a.csv, estimated,
               est_name, a.distances, failed);
    if (rec_rx && rec_ry)
      fmt::print("largest difference from the recorded primary estimate: rx {:.6f} deg, ry {:.6f} deg\n", max_drx,
                 max_dry);
    if (true_rx && true_ry) {
      fmt::print("error against the world's truth ({}, {}):\n  {}: rx {}; ry {}\n", truth_columns.rx.error,
                 truth_columns.ry.error, est_name, replayed_rx.text(), replayed_ry.text());
      if (rec_rx && rec_ry)
        fmt::print("  recorded primary estimate: rx {}; ry {}\n", recorded_rx.text(), recorded_ry.text());
    } else {
      fmt::print("no truth columns ({}, {}) in the run: no error figures (a run on a real plane)\n",
                 truth_columns.rx.error, truth_columns.ry.error);
    }
    fmt::print("wrote {}\n", out.string());
    return kExitOk;
  });
}

}  // namespace

void add_replay_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ReplayArgs>();
  auto* cmd = app.add_subcommand("replay", "re-estimate a recorded run's distances with another estimator");
  cmd->add_option("csv", a->csv, "run.csv of a recorded run")->required()->check(CLI::ExistingFile);
  cmd->add_option("--config", a->config,
                  "configuration (default: the run's effective one, config.yaml, with its --set overrides)");
  cmd->add_option("--estimator", a->estimator, "estimator plugin (default: the configured one)");
  cmd->add_option("--module", a->module, "module instance (default: the first perpendicularity module)");
  cmd->add_option("--distances", a->distances, "filtered (default) or raw distances");
  cmd->add_option("--out", a->out, "output CSV (default: next to run.csv, replay_<estimator>.csv)");
  cmd->add_option("--plugin-path", a->plugin_dirs, "extra plugin directory (repeatable)")->type_name("DIR");
  cmd->callback([&action, a] { action = [a] { return run_replay(*a); }; });
}

}  // namespace mint::perp_tools
