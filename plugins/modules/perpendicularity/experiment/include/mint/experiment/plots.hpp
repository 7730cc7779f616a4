#pragma once
// Figures of a run through gnuplot (experiment/scripts/*.gp, compiled in and written next to the
// plots so they can be re-run by hand). Without gnuplot nothing fails: the result says so.
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <mint/experiment/run_metrics.hpp>
#include <mint/sdk/csv.hpp>

namespace mint::experiment {

inline constexpr const char* kGnuplotInstallHint =
    "gnuplot not found: plots were skipped (CSV, metrics.json and report.md are written). "
    "Install it with: sudo apt-get install gnuplot-nox  (or set MINT_GNUPLOT to its path)";

struct PlotOptions {
  std::string gnuplot;  // program; empty -> $MINT_GNUPLOT, else "gnuplot" on PATH
  bool png = true, svg = true;
  std::size_t max_points = 8000;  // per series; longer series are drawn as a min/max envelope
};

struct Figure {
  std::string name;                          // "fig9_deviation"
  std::string caption;                       // one line for the report
  std::vector<std::filesystem::path> files;  // written images (png, svg)
};

struct PlotResult {
  bool gnuplot_found = false;
  std::vector<Figure> figures;        // only figures whose data exist
  std::vector<std::string> messages;  // skipped figures, gnuplot failures, install hint
};

// Figures 9, 10, 11 of the paper for one run, into `plot_dir` (created).
PlotResult plot_run(const sdk::CsvColumns& run, const ExperimentColumns& columns, const Tolerances& tolerances,
                    const std::filesystem::path& plot_dir, const PlotOptions& options = {});

// One channel of several runs on one time axis (comparison). `series[i]` is run i's (t, y).
PlotResult plot_overlay(const std::vector<std::string>& run_names, const std::vector<Series>& series,
                        const std::string& channel_label, const std::string& figure_name,
                        const std::filesystem::path& plot_dir, const PlotOptions& options = {});

// One metric of several variants: mean with its confidence interval, and every seed's value.
struct IntervalRow {
  std::string name;
  double mean = kNaN, low = kNaN, high = kNaN;
  std::vector<double> values;
};
// How the figure reads: the interval's name in the key, and whether the metric cannot be
// negative (the y axis then starts at 0 or above: it spans the data, padded, never below 0).
struct IntervalStyle {
  std::string interval = "95 % CI (Student t)";
  bool non_negative = false;
};
// The y range drawn: the values' and intervals' span padded by 8 % a side (a flat span by 1 % of
// its value, or 1), clamped at 0 for a non-negative metric. NaN when there is no finite value.
std::pair<double, double> interval_y_range(const std::vector<IntervalRow>& rows, bool non_negative);
PlotResult plot_intervals(const std::vector<IntervalRow>& rows, const std::string& label, const std::string& title,
                          const std::string& figure_name, const std::filesystem::path& plot_dir,
                          const PlotOptions& options = {}, const IntervalStyle& style = {});

// A search's convergence (mint tune): each evaluation's objective value, whether it met the
// constraints, and the best so far (a feasible one first, then the lower value).
struct ConvergencePoint {
  double value = kNaN;
  bool feasible = false;
};
PlotResult plot_convergence(const std::vector<ConvergencePoint>& evaluations, const std::string& title,
                            const std::string& figure_name, const std::filesystem::path& plot_dir,
                            const PlotOptions& options = {});

// The program that will be used, and whether it can be executed.
std::string gnuplot_program(const PlotOptions& options);
bool program_available(const std::string& program);

// Runs `program -e assignments script`, its output appended to `log`. Returns the exit status,
// or -1 when it could not be started.
int run_gnuplot(const std::string& program, const std::string& assignments, const std::filesystem::path& script,
                const std::filesystem::path& log);

// Runs the gnuplot script `script_name` of `dir` with that folder as gnuplot's working folder
// (its relative file names are the folder's; the process's own is left alone). True when it ran;
// otherwise the install hint or the failure, with the log kept as <script>.log, goes to `messages`.
bool run_script_in_folder(const std::filesystem::path& dir, const std::string& script_name, std::ostream& messages);

// A gnuplot single-quoted string literal.
std::string gnuplot_quote(std::string_view text);

// Writes whitespace-separated columns (t, then each series; NaN as "NaN"). When there are more
// than `max_points` rows, each of max_points/2 time buckets is written as two rows holding every
// series' minimum and maximum in the bucket, so the envelope of noisy signals is kept.
void write_plot_data(const std::filesystem::path& file, const std::vector<double>& t,
                     const std::vector<const std::vector<double>*>& series, std::size_t max_points);

// The compiled-in script of that name (e.g. "fig9.gp"); empty if unknown.
std::string_view embedded_script(std::string_view file_name);

}  // namespace mint::experiment
