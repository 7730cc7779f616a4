#pragma once
// Bodies of the `mint` subcommands that belong to the experiment; the CLI only parses options
// and calls these. Each returns a process exit status (0 = success) and never throws.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <mint/experiment/budget.hpp>
#include <mint/experiment/comparison.hpp>
#include <mint/experiment/plots.hpp>
#include <mint/experiment/run_metrics.hpp>

namespace mint::experiment {

// After `mint run`: reads DIR/run.csv (+ DIR/summary.json when present) and writes
// DIR/metrics.json, DIR/plots/fig9_deviation.{png,svg}, fig10_orientation.*, fig11_difference.*
// (when gnuplot is there; otherwise prints how to install it and goes on), and DIR/report.md.
// Returns 1 when run.csv is missing or malformed (message on stderr).
int write_experiment_outputs(const std::filesystem::path& run_dir, const ExperimentColumns& columns,
                             const Tolerances& tolerances);
int write_experiment_outputs(const std::filesystem::path& run_dir, const ExperimentColumns& columns,
                             const Tolerances& tolerances, const PlotOptions& plot, std::ostream& log,
                             std::ostream& err);
// The same, reading run.csv and summary.json in `run_dir` and writing into `out_dir` (created).
int write_experiment_outputs_to(const std::filesystem::path& run_dir, const std::filesystem::path& out_dir,
                                const ExperimentColumns& columns, const Tolerances& tolerances);

// `mint budget`: prints the error budget (Eq. 2, Eq. 3, Monte Carlo). Returns 1 on bad input.
inline constexpr std::uint64_t kBudgetSeed = 1;
inline constexpr std::size_t kBudgetSamples = 100000;
int budget_command(const BudgetInput& input, std::ostream& out);
int budget_command(const BudgetInput& input, std::ostream& out, std::uint64_t seed, std::size_t samples);

// `mint compare NAME=DIR ... --out OUT`: see comparison.hpp.
int write_comparison(const std::vector<std::pair<std::string, std::filesystem::path>>& runs,
                     const std::filesystem::path& out);

}  // namespace mint::experiment
