#pragma once
// Metrics of one run: run.csv columns (named by the running loop; wired in one place,
// ExperimentColumns) -> RunMetrics -> metrics.json.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <mint/experiment/json.hpp>
#include <mint/experiment/metrics.hpp>
#include <mint/sdk/csv.hpp>

namespace mint::experiment {

// Columns of one module-frame axis (rx: rotation about the module's x, ry: about its y). deg.
struct AxisColumns {
  std::string target;             // plane orientation driving this axis (steps are found here)
  std::string response;           // module orientation on the same angle
  std::string error;              // tracking error in the module frame; empty or absent in the
                                  // file -> target - response is used instead
  std::string estimate_raw;       // deviation estimated from raw distances (Fig. 9, black)
  std::string estimate_filtered;  // deviation estimated from filtered distances (Fig. 9, blue)
};

struct ExperimentColumns {
  std::string time = "time_s";
  // Fig. 10: plane and module orientation in BASE, KUKA A, B, C.
  std::array<std::string, 3> plane_abc{"robot.plane_a_deg", "robot.plane_b_deg", "robot.plane_c_deg"};
  std::array<std::string, 3> module_abc{"robot.module_a_deg", "robot.module_b_deg", "robot.module_c_deg"};
  // KUKA C turns about X (-> rx), B about Y (-> ry), with the module square to the plane at the
  // origin.
  AxisColumns rx{"robot.plane_c_deg", "robot.module_c_deg", "perp.plane_rx_true_deg", "perp.raw.theta_rx_deg",
                 "perp.theta_rx_deg"};
  AxisColumns ry{"robot.plane_b_deg", "robot.module_b_deg", "perp.plane_ry_true_deg", "perp.raw.theta_ry_deg",
                 "perp.theta_ry_deg"};
  std::string cycle_us = "cycle_us";  // optional: cycle execution time, for its percentiles
};

// The columns written by the perpendicularity module `perp` and by the world `world` (sim_plane:
// the plane, its pattern, and the truth in its report frame named `perp`): the one place they are
// wired.
ExperimentColumns perpendicularity_columns(const std::string& perp, const std::string& world);

// Tolerance bands of the paper (Sec. 3.1) and the analysis windows.
struct Tolerances {
  double rx_deg = 0.5;
  double ry_deg = 1.5;
  double steady_window_s = 1.0;  // "the last second of each 5 s hold"
  StepDetection steps{};
};

// What the running loop's summary.json says (absent keys stay empty).
struct RunSummary {
  std::optional<double> cycles, overruns, wall_time_s;
};
// Reads summary.json (keys "cycles", "overruns", "wall_time_s", also accepted one level down);
// a missing file gives an empty summary, a malformed one throws std::runtime_error.
RunSummary read_summary(const std::filesystem::path& file);

struct AxisMetrics {
  double tolerance_deg = kNaN;
  std::size_t steps = 0, risen = 0, settled = 0;
  double rise_time_ms_median = kNaN, rise_time_ms_max = kNaN;
  double overshoot_pct_median = kNaN, overshoot_pct_max = kNaN;
  double settling_time_ms_median = kNaN, settling_time_ms_max = kNaN;
  double static_error_mean_deg = kNaN, static_error_max_deg = kNaN;
  double within_tolerance_pct = kNaN;
  TrackingError tracking{};
  double noise_raw_std_deg = kNaN, noise_filtered_std_deg = kNaN;
  std::string error_source;                                              // the column, or "target - response"
  std::vector<double> rise_times_ms, overshoots_pct, settling_times_ms;  // per step
  std::vector<HoldError> hold_errors;                                    // per hold
};

struct RunMetrics {
  std::size_t samples = 0, holds = 0;
  double duration_s = kNaN;
  AxisMetrics rx, ry;
  double within_tolerance_pct = kNaN;  // holds inside the band on both axes
  RunSummary summary;
  double cycle_us_p50 = kNaN, cycle_us_p99 = kNaN, cycle_us_max = kNaN;
  std::vector<std::string> missing_columns;  // configured but not in run.csv
  std::vector<std::string> notes;
  std::vector<Hold> hold_list;
};

// Throws sdk::CsvError when the time column is missing; other missing columns are reported in
// `missing_columns` and their metrics are NaN (null in JSON).
RunMetrics compute_metrics(const sdk::CsvColumns& run, const ExperimentColumns& columns, const Tolerances& tolerances,
                           const RunSummary& summary = {});

// metrics.json (keys in docs/metrics.md).
JsonObject metrics_json(const RunMetrics& m);

// An axis's series from the table (NaN-filled when the column is absent).
Series series_of(const sdk::CsvColumns& run, const std::string& time_column, const std::string& column);
// The error series an axis's metrics use (module-frame error column, else target - response).
Series axis_error(const sdk::CsvColumns& run, const std::string& time_column, const AxisColumns& axis,
                  std::string* source = nullptr);

}  // namespace mint::experiment
