// `mint experiment`: runs the paper's experiment offline and writes run.csv, metrics.json, the
// figures and report.md; `--analyse-only DIR` does the second half for a run recorded by `mint run`.
// The running loop is the core's; metrics, plots and the report are mint_experiment's.
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/experiment/commands.hpp>
#include <mint/experiment/pattern.hpp>
#include <mint/experiment/progress.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>

namespace mint::perp_tools {

namespace {

// Tolerance bands: the module's square_tolerance_deg (the paper: 0.5 deg about x, 1.5 about y).
experiment::Tolerances tolerances_of(const core::PluginEntry& perp) {
  experiment::Tolerances t;
  if (perp.params.has("square_tolerance_deg")) {
    const auto tol = perp.params.numbers<2>("square_tolerance_deg");
    t.rx_deg = tol[0];
    t.ry_deg = tol[1];
  }
  return t;
}

// The world whose report frame (named after the module) holds the truth (docs/simulation.md).
std::string world_of(const core::RunConfig& cfg) { return cfg.world ? cfg.world->instance : "world"; }

const core::PluginEntry* find_perpendicularity(const core::RunConfig& cfg) {
  for (const auto& m : cfg.modules)
    if (m.plugin == "perpendicularity") return &m;
  return nullptr;
}

double pattern_length_s(const core::RunConfig& cfg) {
  if (!cfg.world) return sdk::kNaN;
  const sdk::Params world = cfg.world->params;
  if (!world.has("pattern")) return sdk::kNaN;
  return experiment::pattern_duration_s(experiment::read_pattern(world.file_path("pattern")));
}

struct ExperimentArgs {
  ConfigOptions cfg;
  std::string analyse_only;  // a recorded run directory: analyse it, run nothing
  std::string out = "runs/experiment";
  bool out_given = false;  // --out on the command line (--analyse-only writes there, else beside run.csv)
  std::string duration;
  bool quiet = false;
  bool no_progress = false;
  // `mint compare`'s runs: metrics.json only (computed from the rows in memory, no second read of
  // a file), run.csv only with keep_csv; an interrupted run leaves no metrics.json (exit 130).
  bool metrics_only = false;
  bool keep_csv = false;
  std::string command_line;  // run_identity(), written to command.txt with metrics_only (compare resumes by it)
};

// The configuration a recorded run was made with: the one given, else summary.json's "config".
std::string config_of_run(const ExperimentArgs& a) {
  if (!a.cfg.config.empty()) return a.cfg.config;
  if (auto eff = effective_config_of(a.analyse_only)) return eff->file;
  const std::filesystem::path summary = std::filesystem::path(a.analyse_only) / "summary.json";
  std::ifstream in(summary);
  if (!in)
    throw std::runtime_error(summary.string() +
                             ": not found; name the run's configuration: mint experiment CONFIG --analyse-only " +
                             a.analyse_only);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("config") || !j["config"].is_string())
    throw std::runtime_error(
        summary.string() +
        ": no \"config\" entry; name the run's configuration: mint experiment CONFIG --analyse-only " + a.analyse_only);
  return j["config"].get<std::string>();
}

// `--analyse-only DIR`: the metrics, figures and report of a run recorded by `mint run` (over
// RSI, say, where the experiment cannot run the loop itself: it forces the offline clock).
int analyse_recorded_run(const ExperimentArgs& a) {
  return reporting_errors([&]() -> int {
    std::vector<core::Override> overrides;
    for (const auto& s : a.cfg.sets) overrides.push_back(core::parse_override(s));
    const auto eff = a.cfg.config.empty() ? effective_config_of(a.analyse_only) : std::nullopt;
    const core::RunConfig cfg =
        eff ? core::parse_config(eff->text, eff->file, overrides) : core::load_config(config_of_run(a), overrides);
    const auto* perp = find_perpendicularity(cfg);
    if (!perp) {
      fmt::print(std::cerr, "mint: error: {}: the experiment needs a module with plugin: perpendicularity\n", cfg.file);
      return kExitConfigError;
    }
    // --out given: the outputs go there (the recorded run stays as it was); else beside run.csv.
    const std::string out = a.out_given ? a.out : a.analyse_only;
    const int rc = experiment::write_experiment_outputs_to(
        a.analyse_only, out, experiment::perpendicularity_columns(perp->instance, world_of(cfg)), tolerances_of(*perp));
    if (rc != 0) return kExitFailure;
    fmt::print("wrote {}/metrics.json, {}/report.md and plots in {}/plots\n", out, out, out);
    return kExitOk;
  });
}

// Keeps the columns the metrics need from each recorded row (called on the recorder's writer thread).
class RowCollector {
 public:
  explicit RowCollector(const experiment::ExperimentColumns& c) {
    wanted_ = {c.time, c.cycle_us};
    for (const auto& n : c.plane_abc) wanted_.push_back(n);
    for (const auto& n : c.module_abc) wanted_.push_back(n);
    for (const auto* axis : {&c.rx, &c.ry})
      for (const auto* n :
           {&axis->target, &axis->response, &axis->error, &axis->estimate_raw, &axis->estimate_filtered})
        wanted_.push_back(*n);
  }
  void add(const std::vector<std::string>& names, const double* row) {
    if (!ready_) {
      for (const auto& w : wanted_) {
        const auto it = std::find(names.begin(), names.end(), w);
        if (it == names.end() || std::find(table_.names.begin(), table_.names.end(), w) != table_.names.end()) continue;
        table_.names.push_back(w);
        index_.push_back(static_cast<std::size_t>(it - names.begin()));
      }
      table_.columns.resize(table_.names.size());
      ready_ = true;
    }
    for (std::size_t i = 0; i < index_.size(); ++i) table_.columns[i].push_back(row[index_[i]]);
  }
  const sdk::CsvColumns& table() {
    table_.file = "<the run's rows>";
    return table_;
  }

 private:
  std::vector<std::string> wanted_;
  std::vector<std::size_t> index_;
  sdk::CsvColumns table_;
  bool ready_ = false;
};

// metrics.json from the rows in memory, written whole (a temporary file renamed), then command.txt.
bool write_metrics_only(const ExperimentArgs& a, const sdk::CsvColumns& table,
                        const experiment::ExperimentColumns& columns, const experiment::Tolerances& tol) {
  try {
    if (!table.find(columns.time)) throw std::runtime_error("the run recorded no row");
    const auto dir = std::filesystem::path(a.out);
    const auto m = experiment::compute_metrics(table, columns, tol, experiment::read_summary(dir / "summary.json"));
    {
      std::ofstream out(dir / "metrics.json.tmp");
      out << experiment::metrics_json(m).dump();
      if (!out) throw std::runtime_error("cannot write " + (dir / "metrics.json.tmp").string());
    }
    std::filesystem::rename(dir / "metrics.json.tmp", dir / "metrics.json");
    std::ofstream(dir / "command.txt") << a.command_line;
    if (!a.quiet) fmt::print("wrote {}/metrics.json\n", a.out);
    return true;
  } catch (const std::exception& e) {
    fmt::print(std::cerr, "mint: error: experiment: {}\n", e.what());
    return false;
  }
}

int run_experiment(const ExperimentArgs& a) {
  if (!a.analyse_only.empty()) return analyse_recorded_run(a);
  if (a.cfg.config.empty()) {
    fmt::print(std::cerr, "mint: error: experiment: CONFIG is required (or --analyse-only DIR)\n");
    return kExitConfigError;
  }
  SessionTweaks tw;
  tw.clock = sdk::ClockKind::offline;
  install_stop_signals();
  if (a.quiet) core::default_logger()->set_level(spdlog::level::warn);  // the plugins' creation too, as mint run
  return with_runtime(a.cfg, tw, [&](core::Runtime& rt) {
    const auto* perp = find_perpendicularity(rt.config());
    if (!perp) {
      fmt::print(std::cerr, "mint: error: {}: the experiment needs a module with plugin: perpendicularity\n",
                 rt.config().file);
      return kExitConfigError;
    }
    const double length_s = pattern_length_s(rt.config());
    core::RunOptions opt;
    opt.out_dir = a.out;
    opt.quiet = a.quiet;
    opt.stop_flag = stop_flag();
    if (!a.duration.empty()) opt.stop_after.duration_s = parse_duration_s(a.duration);
    else if (!std::isfinite(length_s)) opt.stop_after.duration_s = 60.0;
    const double total = opt.stop_after.duration_s ? *opt.stop_after.duration_s : length_s;
    experiment::ProgressBar bar(std::cerr, total, "s", !a.no_progress && experiment::is_terminal(stderr));
    const double period_s = static_cast<double>(rt.config().cycle.period_ns) * 1e-9;
    opt.on_progress = [&](double, std::uint64_t tick) { bar.update(static_cast<double>(tick) * period_s); };
    const auto columns = experiment::perpendicularity_columns(perp->instance, world_of(rt.config()));
    RowCollector rows(columns);
    if (a.metrics_only) {
      opt.write_csv = a.keep_csv;
      opt.on_row = [&rows](const std::vector<std::string>& names, const double* row) { rows.add(names, row); };
    }
    const auto r = rt.run(opt);
    bar.finish();
    if (!a.quiet) print_run_result(r);
    if (a.metrics_only) {
      if (stop_flag()->load()) {
        fmt::print(std::cerr, "mint: experiment interrupted: no metrics.json written in {}\n", a.out);
        return 130;
      }
      return write_metrics_only(a, rows.table(), columns, tolerances_of(*perp)) && r.rows_dropped == 0 ? kExitOk
                                                                                                       : kExitFailure;
    }
    const int rc = experiment::write_experiment_outputs(a.out, columns, tolerances_of(*perp));
    if (rc != 0) return kExitFailure;
    fmt::print("wrote {}/metrics.json, {}/report.md and plots in {}/plots\n", a.out, a.out, a.out);
    return r.rows_dropped == 0 ? kExitOk : kExitFailure;
  });
}

}  // namespace

void add_experiment_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<ExperimentArgs>();
  auto* cmd =
      app.add_subcommand("experiment", "run the paper's experiment offline: run.csv, metrics.json, plots, report.md");
  cmd->add_option("config", a->cfg.config, "configuration file (YAML); with --analyse-only: default summary.json's")
      ->check(CLI::ExistingFile);
  cmd->add_option("--set", a->cfg.sets, "override a configuration value: key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--plugin-path", a->cfg.plugin_dirs, "extra plugin directory (repeatable)")->type_name("DIR");
  cmd->add_option("--analyse-only", a->analyse_only, "analyse a run recorded by `mint run` in DIR; run nothing")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  auto* out_opt = cmd->add_option("--out", a->out, "output directory (with --analyse-only: default DIR itself)");
  cmd->add_option("--duration", a->duration, "stop early (default: the end of the pattern)")
      ->check(duration_validator());
  cmd->add_flag("--quiet", a->quiet, "no log lines");
  cmd->add_flag("--no-progress", a->no_progress, "no progress bar");
  cmd->add_flag("--metrics-only", a->metrics_only,
                "only metrics.json (from the rows in memory) and summary.json: no run.csv, plots or report");
  cmd->add_flag("--keep-csv", a->keep_csv, "with --metrics-only: write run.csv too");
  cmd->callback([&action, a, out_opt] {
    a->out_given = out_opt->count() > 0;
    a->command_line = run_identity(a->cfg.config, a->cfg.sets, a->duration);
    action = [a] { return run_experiment(*a); };
  });
}

}  // namespace mint::perp_tools
