#pragma once
// Several runs side by side: a markdown table and a CSV of their metrics, and overlay plots.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <mint/experiment/plots.hpp>
#include <mint/experiment/run_metrics.hpp>

namespace mint::experiment {

// A run's metrics flattened to key paths ("rise_time_ms.rx") and numbers (NaN for null).
using FlatMetrics = std::vector<std::pair<std::string, double>>;

// Flattens the numbers of a metrics.json text (objects nest with '.', strings and lists skipped).
// Throws std::runtime_error on malformed JSON.
FlatMetrics flatten_metrics_json(const std::string& json_text, const std::string& file_name);

// The headline keys shown in the markdown table, in order.
const std::vector<std::string>& headline_metric_keys();

// Markdown table: one row a headline metric, one column a run.
std::string comparison_markdown(const std::vector<std::pair<std::string, FlatMetrics>>& runs);
// CSV: header "run,<every key seen, in first-seen order>", one row a run, empty for missing/NaN.
std::string comparison_csv(const std::vector<std::pair<std::string, FlatMetrics>>& runs);

struct ComparisonOptions {
  ExperimentColumns columns{};
  Tolerances tolerances{};
  std::vector<std::string> overlay_channels;  // extra run.csv columns to overlay
  PlotOptions plot{};
};

// For each run directory: metrics.json if present, else computed from run.csv. Writes into
// `out`: comparison.md, comparison.csv, overlay plots of the tracking error (rx, ry) and of each
// overlay channel. Returns 0, or 1 with a message on `err` when a run cannot be read.
int write_comparison(const std::vector<std::pair<std::string, std::filesystem::path>>& runs,
                     const std::filesystem::path& out, const ComparisonOptions& options, std::ostream& log,
                     std::ostream& err);

}  // namespace mint::experiment
