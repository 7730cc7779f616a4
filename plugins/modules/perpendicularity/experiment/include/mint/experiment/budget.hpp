#pragma once
// The error budget of the tangent formula (paper Eq. 1-3, docs/conventions.md §Error budget): the
// sensor-error bound of Eq. 2, the propagated angle error of Eq. 3 for both axes, and a seeded
// Monte-Carlo check.
#include <cstddef>
#include <cstdint>
#include <string>

namespace mint::experiment {

struct BudgetInput {
  double L1_mm, L2_mm;         // S1-S2 and S1-S3 distances
  double dL1_mm, dL2_mm;       // their uncertainties (Eq. 2 assumes 0)
  double sigma_mm[3];          // error of S1, S2, S3 (see accuracy_basis)
  double s_mm[3];              // readings of S1, S2, S3 at the operating point
  std::string accuracy_basis;  // what sigma_mm is, e.g. "repeatability after calibration"
  double target_deg = 0.1;     // Eq. 2's target accuracy (1/10 of the +-1 deg specification)
};

// The paper's configurations.
BudgetInput prototype_budget_input();  // L1 100, L2 85, repeatability 0.254 / 0.938 / 0.254 mm
BudgetInput dfp_budget_input();        // L1 = L2 = 20, Wenglor CP08MHT80 10 um

// One axis: theta_Ry from the S1-S2 pair over L1, theta_Rx from the S1-S3 pair over L2.
struct AxisBudget {
  std::string name;  // "theta_Rx" / "theta_Ry"
  double L_mm = 0, dL_mm = 0, ds1_mm = 0, ds_other_mm = 0, s1_mm = 0, s_other_mm = 0;
  double theta0_rad = 0;          // atan((s_other - s1) / L), magnitude convention of Eq. 1
  double eq2_sum_mm = 0;          // |ds1| + |ds_other|
  bool eq2_ok = false;            // eq2_sum_mm <= Eq. 2 bound
  double eq3_sensor_rad = 0;      // (|ds_other| + |ds1|) L / (L^2 + d^2)
  double eq3_length_rad = 0;      // |dL| |d| / (L^2 + d^2)
  double eq3_rad = 0;             // their sum: worst case, to first order
  double corner_worst_rad = 0;    // exact worst case over the corners of the error box
  double rss_sigma_rad = 0;       // first-order standard deviation if the errors are 1-sigma
  double mc_std_rad = 0;          // Monte Carlo, Gaussian errors with sigma = the given errors
  double mc_max_uniform_rad = 0;  // Monte Carlo, uniform errors within +-the given errors
};

struct BudgetReport {
  BudgetInput input;
  double eq2_bound_mm = 0;  // min(L1, L2) * tan(target)
  AxisBudget rx, ry;
  std::uint64_t seed = 0;
  std::size_t samples = 0;
};

// Throws std::invalid_argument for non-positive L, negative errors or zero samples.
BudgetReport compute_budget(const BudgetInput& input, std::uint64_t seed, std::size_t samples);
std::string format_budget(const BudgetReport& report);

// Eq. 3 for one pair (rad), and the tangent formula it linearises.
double eq3_rad(double L_mm, double dL_mm, double s1_mm, double ds1_mm, double s_mm, double ds_mm);
double tangent_angle_rad(double L_mm, double s1_mm, double s_mm);

}  // namespace mint::experiment
