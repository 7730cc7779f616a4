#include <mint/experiment/commands.hpp>

#include <fstream>
#include <iostream>

#include <mint/experiment/report.hpp>

namespace mint::experiment {
namespace fs = std::filesystem;

namespace {
int write_outputs(const fs::path& run_dir, const fs::path& out_dir, const ExperimentColumns& columns,
                  const Tolerances& tolerances, const PlotOptions& plot, std::ostream& log, std::ostream& err) {
  try {
    fs::create_directories(out_dir);
    const fs::path csv = run_dir / "run.csv";
    if (!fs::exists(csv)) {
      err << "experiment: " << csv.string() << " does not exist\n";
      return 1;
    }
    const sdk::CsvColumns table = sdk::read_csv_columns(csv);
    const RunMetrics metrics = compute_metrics(table, columns, tolerances, read_summary(run_dir / "summary.json"));
    {
      std::ofstream out(out_dir / "metrics.json");
      out << metrics_json(metrics).dump();
      if (!out) {
        err << "experiment: cannot write " << (out_dir / "metrics.json").string() << "\n";
        return 1;
      }
    }
    log << "wrote " << (out_dir / "metrics.json").string() << "\n";
    const PlotResult plots = plot_run(table, columns, tolerances, out_dir / "plots", plot);
    for (const auto& msg : plots.messages) err << "experiment: " << msg << "\n";
    for (const auto& f : plots.figures)
      for (const auto& file : f.files) log << "wrote " << file.string() << "\n";
    std::ofstream(out_dir / "report.md") << render_report(metrics, plots, out_dir, columns, tolerances);
    log << "wrote " << (out_dir / "report.md").string() << "\n";
    for (const auto& c : metrics.missing_columns) err << "experiment: column '" << c << "' not in run.csv\n";
    return 0;
  } catch (const std::exception& e) {
    err << "experiment: " << e.what() << "\n";
    return 1;
  }
}
}  // namespace

int write_experiment_outputs(const fs::path& run_dir, const ExperimentColumns& columns, const Tolerances& tolerances) {
  return write_experiment_outputs(run_dir, columns, tolerances, PlotOptions{}, std::cout, std::cerr);
}

int write_experiment_outputs(const fs::path& run_dir, const ExperimentColumns& columns, const Tolerances& tolerances,
                             const PlotOptions& plot, std::ostream& log, std::ostream& err) {
  return write_outputs(run_dir, run_dir, columns, tolerances, plot, log, err);
}

int write_experiment_outputs_to(const fs::path& run_dir, const fs::path& out_dir, const ExperimentColumns& columns,
                                const Tolerances& tolerances) {
  return write_outputs(run_dir, out_dir, columns, tolerances, PlotOptions{}, std::cout, std::cerr);
}

int budget_command(const BudgetInput& input, std::ostream& out) {
  return budget_command(input, out, kBudgetSeed, kBudgetSamples);
}

int budget_command(const BudgetInput& input, std::ostream& out, std::uint64_t seed, std::size_t samples) {
  try {
    out << format_budget(compute_budget(input, seed, samples));
    return 0;
  } catch (const std::exception& e) {
    out << "budget: " << e.what() << "\n";
    return 1;
  }
}

int write_comparison(const std::vector<std::pair<std::string, fs::path>>& runs, const fs::path& out) {
  try {
    return write_comparison(runs, out, ComparisonOptions{}, std::cout, std::cerr);
  } catch (const std::exception& e) {
    std::cerr << "compare: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace mint::experiment
