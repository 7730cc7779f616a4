#pragma once
// Variants run over seeds, compared: per variant and metric the mean, standard deviation and 95 %
// confidence interval over the seeds, a ranking by one metric with a paired t-test against the
// best (Holm-corrected), variants with identical runs (to a relative 1e-9) flagged, runs that
// failed listed with their error, and an interval figure per chosen metric.
// docs/metrics.md "Over seeds" and docs/experiment.md "Comparing runs".
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include <mint/experiment/comparison.hpp>
#include <mint/experiment/plots.hpp>
#include <mint/experiment/stats.hpp>

namespace mint::experiment {

// Which way a metric is better, and its unit, from its key (rise_time_ms.rx: ms, lower).
enum class Better { lower, higher, closer_to_zero, none };
struct MetricInfo {
  std::string unit;  // "ms", "%", "°", "" (a count)
  Better better = Better::none;
  bool non_negative = true;  // false only for signed means (tracking_error_deg.<axis>.mean)
};
MetricInfo metric_info(const std::string& key);
const char* to_string(Better b) noexcept;
// Keys that describe the machine or the run's length rather than the loop (wall_time_s,
// cycle_us.*, overruns, cycles, samples, duration_s, holds, tolerance_deg.*): not compared.
bool is_bookkeeping_key(const std::string& key);

// The summary of a metric's values over seeds: a bootstrap percentile interval for a metric that
// cannot be negative (it stays inside the values' range), Student t for a signed one.
Summary summarize_metric(const std::string& key, const std::vector<double>& values, double confidence = 0.95);

// The metric keys of the comparison tables, in order (the headline metrics, then the step counts).
const std::vector<std::string>& compared_metric_keys();

// A run that did not finish: its seed and why (the run's last error line, or its exit code).
struct FailedRun {
  std::uint64_t seed = 0;
  std::string error;
};

struct VariantRuns {
  std::string name;
  std::vector<std::pair<std::string, std::string>> coordinates;  // sweep axis label, value
  std::vector<std::uint64_t> seeds;                              // one a run, same order as runs
  std::vector<FlatMetrics> runs;
  std::vector<FailedRun> failed;  // kept in the comparison, marked failed
};

// The values of `key` per seed of a variant, in `seeds` order (NaN where absent).
std::vector<double> values_of(const VariantRuns& v, const std::string& key, const std::vector<std::uint64_t>& seeds);

// Groups of variants (indices, at least two each) whose runs give the same value of every
// compared metric on every common seed (at least one), to numerically_equal's relative 1e-9.
// `exact`: whether every value was bit-identical too.
struct IdenticalGroup {
  std::vector<std::size_t> variants;
  bool exact = true;
};
std::vector<IdenticalGroup> identical_groups(const std::vector<VariantRuns>& variants);

struct RankRow {
  std::size_t variant = 0;
  Summary summary;
  PairedTest vs_best;    // against the first row; n = 0 for the best itself
  double p_holm = kNaN;  // vs_best.p Holm-adjusted over the m rows compared with the best
  bool significant = false;
};
// Variants ordered by the mean of `key` (in its better direction; closer_to_zero by |value|);
// each compared with the best by a paired t-test over their common seeds; significant when the
// Holm-adjusted p < alpha and the variants are not numerically equal. Variants without a value
// of the metric come last.
std::vector<RankRow> rank_variants(const std::vector<VariantRuns>& variants, const std::string& key,
                                   double alpha = 0.05);

struct GridComparisonOptions {
  std::string rank;                       // metric key; empty: no ranking
  std::vector<std::string> plot_metrics;  // an interval figure each
  PlotOptions plot{};
  double alpha = 0.05;
  std::string title = "Comparison";
  std::vector<std::string> notes;  // lines written under the title (the command, the seeds)
};

std::string grid_comparison_markdown(const std::vector<VariantRuns>& variants, const GridComparisonOptions& options);
// Long format: variant, the sweep coordinates, metric, unit, better, n, mean, std, ci95_low, ci95_high.
std::string grid_comparison_csv(const std::vector<VariantRuns>& variants);
// One row a run: variant, seed, every metric key seen.
std::string grid_runs_csv(const std::vector<VariantRuns>& variants);

// Writes comparison.md, comparison.csv, runs.csv and plots/metric_<key>.{png,svg}. Returns 0, or 1
// with a message on `err` (an unknown --rank or --plot metric: the message lists the keys).
int write_grid_comparison(const std::vector<VariantRuns>& variants, const std::filesystem::path& out,
                          const GridComparisonOptions& options, std::ostream& log, std::ostream& err);

}  // namespace mint::experiment
