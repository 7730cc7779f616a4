#pragma once
// report.md of one run: every figure beside the paper's, and the plots embedded.
#include <filesystem>
#include <string>

#include <mint/experiment/plots.hpp>
#include <mint/experiment/run_metrics.hpp>

namespace mint::experiment {

// The paper's figures (COBEM-2017-0994, Sec. 4), for the report and for tests.
struct PaperFigures {
  static constexpr double noise_raw_deg = 1.2;        // "variance ... reaches 1.2 deg" (raw)
  static constexpr double noise_filtered_deg = 0.20;  // Kalman-filtered
  static constexpr double rise_time_ms = 280.0;
  static constexpr double mean_error_c_deg = 0.210;    // angle C, S1-S2 pair (theta_Ry here)
  static constexpr double mean_error_a_deg = -0.0171;  // angle A, S1-S3 pair (theta_Rx here)
  static constexpr double tolerance_rx_deg = 0.5, tolerance_ry_deg = 1.5;
};

// Markdown; image links are relative to `run_dir` (where report.md is written).
std::string render_report(const RunMetrics& metrics, const PlotResult& plots, const std::filesystem::path& run_dir,
                          const ExperimentColumns& columns, const Tolerances& tolerances);

}  // namespace mint::experiment
