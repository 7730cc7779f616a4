#pragma once
// A synthetic run directory (run.csv + summary.json) with known dynamics, standing in for
// `mint run` in tests and for looking at the figures: the plane follows a pattern; each module
// axis follows its target through a dead zone (the paper's tolerance) and a second-order
// response; the estimates are the true deviation plus white noise (raw) and low-passed (filtered).
#include <cstdint>
#include <filesystem>
#include <vector>

#include <mint/experiment/pattern.hpp>

namespace mint::testing {

struct SyntheticRun {
  double dt_s = 0.012;
  double zeta = 0.5, wn_rad_s = 9.0;  // response of the module to a new reference
  double tol_rx_deg = 0.5, tol_ry_deg = 1.5;
  double noise_raw_deg = 0.4;  // white noise of the raw estimate (1 sigma)
  double filter_alpha = 0.1;   // filtered = exponential smoothing of raw
  std::uint64_t seed = 1;
};

// Writes dir/run.csv and dir/summary.json; column names are ExperimentColumns' defaults.
void write_synthetic_run(const std::filesystem::path& dir, const std::vector<experiment::PatternSegment>& pattern,
                         const SyntheticRun& options = {});

}  // namespace mint::testing
