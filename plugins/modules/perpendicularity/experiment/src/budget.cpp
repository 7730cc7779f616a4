// Error budget of the tangent formula. Eq. 3 is the first-order worst case (sum of absolute
// partial derivatives times the errors); the Monte Carlo runs the nonlinear formula itself.
#include <mint/experiment/budget.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

namespace mint::experiment {
namespace {

constexpr double kPi = 3.14159265358979323846;
double deg(double rad) { return rad * 180.0 / kPi; }
double rad(double deg) { return deg * kPi / 180.0; }

AxisBudget axis_budget(const std::string& name, double L, double dL, double s1, double ds1, double s, double ds,
                       double bound_mm) {
  AxisBudget a;
  a.name = name;
  a.L_mm = L, a.dL_mm = dL, a.s1_mm = s1, a.ds1_mm = ds1, a.s_other_mm = s, a.ds_other_mm = ds;
  a.theta0_rad = tangent_angle_rad(L, s1, s);
  a.eq2_sum_mm = std::abs(ds1) + std::abs(ds);
  a.eq2_ok = a.eq2_sum_mm <= bound_mm;
  const double d = s - s1;
  const double den = L * L + d * d;
  a.eq3_sensor_rad = (std::abs(ds) + std::abs(ds1)) * L / den;
  a.eq3_length_rad = std::abs(dL) * std::abs(d) / den;
  a.eq3_rad = a.eq3_sensor_rad + a.eq3_length_rad;
  a.rss_sigma_rad = std::sqrt((ds * ds + ds1 * ds1) * L * L + dL * dL * d * d) / den;
  // theta is monotonic in each variable separately, so the box's extremes are at its corners.
  for (int c = 0; c < 8; ++c) {
    const double e1 = (c & 1 ? ds1 : -ds1), e = (c & 2 ? ds : -ds), eL = (c & 4 ? dL : -dL);
    a.corner_worst_rad =
        std::max(a.corner_worst_rad, std::abs(tangent_angle_rad(L + eL, s1 + e1, s + e) - a.theta0_rad));
  }
  return a;
}

void monte_carlo(AxisBudget& a, std::mt19937_64& rng, std::size_t samples) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  double sum = 0.0, squares = 0.0, max_uniform = 0.0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double g = tangent_angle_rad(a.L_mm + a.dL_mm * normal(rng), a.s1_mm + a.ds1_mm * normal(rng),
                                       a.s_other_mm + a.ds_other_mm * normal(rng)) -
                     a.theta0_rad;
    sum += g;
    squares += g * g;
    const double u = tangent_angle_rad(a.L_mm + a.dL_mm * uniform(rng), a.s1_mm + a.ds1_mm * uniform(rng),
                                       a.s_other_mm + a.ds_other_mm * uniform(rng)) -
                     a.theta0_rad;
    max_uniform = std::max(max_uniform, std::abs(u));
  }
  const double n = static_cast<double>(samples);
  const double mean = sum / n;
  a.mc_std_rad = std::sqrt(std::max(0.0, squares / n - mean * mean) * n / std::max(1.0, n - 1.0));
  a.mc_max_uniform_rad = max_uniform;
}

std::string line(const char* label, double rx, double ry, const char* unit, int precision) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "  %-44s %12.*f %12.*f  %s\n", label, precision, rx, precision, ry, unit);
  return buf;
}

}  // namespace

double tangent_angle_rad(double L_mm, double s1_mm, double s_mm) { return std::atan((s_mm - s1_mm) / L_mm); }

double eq3_rad(double L_mm, double dL_mm, double s1_mm, double ds1_mm, double s_mm, double ds_mm) {
  const double d = s_mm - s1_mm;
  const double den = L_mm * L_mm + d * d;
  return (std::abs(ds_mm) + std::abs(ds1_mm)) * L_mm / den + std::abs(dL_mm) * std::abs(d) / den;
}

BudgetInput prototype_budget_input() {
  return {100.0,
          85.0,
          0.0,
          0.0,
          {0.254, 0.938, 0.254},
          {100.0, 100.0, 100.0},
          "repeatability after calibration (paper Sec. 2.1: 0.254 mm S1, S3; 0.938 mm S2)",
          0.1};
}

BudgetInput dfp_budget_input() {
  return {20.0,
          20.0,
          0.0,
          0.0,
          {0.010, 0.010, 0.010},
          {40.0, 40.0, 40.0},
          "datasheet accuracy, Wenglor CP08MHT80 (paper Table 1: 10 um)",
          0.1};
}

BudgetReport compute_budget(const BudgetInput& in, std::uint64_t seed, std::size_t samples) {
  if (!(in.L1_mm > 0.0) || !(in.L2_mm > 0.0)) throw std::invalid_argument("budget: L1_mm and L2_mm must be > 0");
  if (in.dL1_mm < 0.0 || in.dL2_mm < 0.0 || in.sigma_mm[0] < 0.0 || in.sigma_mm[1] < 0.0 || in.sigma_mm[2] < 0.0)
    throw std::invalid_argument("budget: errors (dL*_mm, sigma_mm) must be >= 0");
  if (!(in.target_deg > 0.0 && in.target_deg < 45.0))
    throw std::invalid_argument("budget: target_deg must be in (0, 45)");
  if (samples == 0) throw std::invalid_argument("budget: samples must be > 0");
  BudgetReport r;
  r.input = in;
  r.seed = seed;
  r.samples = samples;
  r.eq2_bound_mm = std::min(in.L1_mm, in.L2_mm) * std::tan(rad(in.target_deg));
  // theta_Rx: S1-S3 over L2; theta_Ry: S1-S2 over L1 (docs/conventions.md §Error budget).
  r.rx = axis_budget("theta_Rx", in.L2_mm, in.dL2_mm, in.s_mm[0], in.sigma_mm[0], in.s_mm[2], in.sigma_mm[2],
                     r.eq2_bound_mm);
  r.ry = axis_budget("theta_Ry", in.L1_mm, in.dL1_mm, in.s_mm[0], in.sigma_mm[0], in.s_mm[1], in.sigma_mm[1],
                     r.eq2_bound_mm);
  std::mt19937_64 rng(seed);
  monte_carlo(r.rx, rng, samples);
  monte_carlo(r.ry, rng, samples);
  return r;
}

std::string format_budget(const BudgetReport& r) {
  const auto& in = r.input;
  std::ostringstream out;
  char buf[256];
  out << "Error budget of the tangent formula (paper Eq. 1-3)\n";
  std::snprintf(buf, sizeof buf, "  L1 = %.3f mm (S1-S2), L2 = %.3f mm (S1-S3), dL1 = %.3f mm, dL2 = %.3f mm\n",
                in.L1_mm, in.L2_mm, in.dL1_mm, in.dL2_mm);
  out << buf;
  std::snprintf(buf, sizeof buf, "  sensor errors S1, S2, S3 = %.4f, %.4f, %.4f mm  [%s]\n", in.sigma_mm[0],
                in.sigma_mm[1], in.sigma_mm[2], in.accuracy_basis.c_str());
  out << buf;
  std::snprintf(buf, sizeof buf, "  readings s1, s2, s3 = %.3f, %.3f, %.3f mm\n\n", in.s_mm[0], in.s_mm[1], in.s_mm[2]);
  out << buf;
  std::snprintf(buf, sizeof buf, "Eq. 2: |ds1| + |ds| <= min(L1, L2) * tan(%.3g deg) = %.1f um\n", in.target_deg,
                r.eq2_bound_mm * 1000.0);
  out << buf;
  std::snprintf(buf, sizeof buf, "  theta_Rx pair S1+S3: %.1f um -> %s;  theta_Ry pair S1+S2: %.1f um -> %s\n\n",
                r.rx.eq2_sum_mm * 1000.0, r.rx.eq2_ok ? "meets it" : "EXCEEDS it", r.ry.eq2_sum_mm * 1000.0,
                r.ry.eq2_ok ? "meets it" : "EXCEEDS it");
  out << buf;
  std::snprintf(buf, sizeof buf, "  %-44s %12s %12s\n", "", "theta_Rx", "theta_Ry");
  out << buf;
  out << line("angle at the operating point", deg(r.rx.theta0_rad), deg(r.ry.theta0_rad), "deg", 4);
  out << line("Eq. 3 sensor term (|ds| + |ds1|) L/(L^2+d^2)", deg(r.rx.eq3_sensor_rad), deg(r.ry.eq3_sensor_rad), "deg",
              4);
  out << line("Eq. 3 length term |dL| |d|/(L^2+d^2)", deg(r.rx.eq3_length_rad), deg(r.ry.eq3_length_rad), "deg", 4);
  out << line("Eq. 3 worst case (expected accuracy, +-)", deg(r.rx.eq3_rad), deg(r.ry.eq3_rad), "deg", 4);
  out << line("exact worst case (corners of the error box)", deg(r.rx.corner_worst_rad), deg(r.ry.corner_worst_rad),
              "deg", 4);
  std::snprintf(buf, sizeof buf, "Monte Carlo, %zu samples, seed %llu:\n", r.samples,
                static_cast<unsigned long long>(r.seed));
  out << buf;
  out << line("uniform errors within +-error: max |dtheta|", deg(r.rx.mc_max_uniform_rad), deg(r.ry.mc_max_uniform_rad),
              "deg", 4);
  out << line("errors as 1-sigma Gaussians: std(theta)", deg(r.rx.mc_std_rad), deg(r.ry.mc_std_rad), "deg", 4);
  out << line("first-order std (root sum of squares)", deg(r.rx.rss_sigma_rad), deg(r.ry.rss_sigma_rad), "deg", 4);
  return out.str();
}

}  // namespace mint::experiment
