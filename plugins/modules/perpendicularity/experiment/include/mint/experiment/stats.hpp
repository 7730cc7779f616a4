#pragma once
// Statistics over replicates (seeds) of one variant: mean, standard deviation, a 95 % confidence
// interval of the mean (Student t, or a bootstrap percentile interval for a metric that cannot be
// negative), the paired t-test between two variants on common seeds with a numerical tolerance,
// and Holm's correction for several tests. docs/metrics.md "Over seeds" states the same definitions.
#include <cstddef>
#include <utility>
#include <vector>

#include <mint/experiment/metrics.hpp>

namespace mint::experiment {

// Student's t distribution with `dof` degrees of freedom (dof > 0): P(T <= t).
double student_t_cdf(double t, double dof);
// Its quantile: the t with student_t_cdf(t, dof) = p, 0 < p < 1 (bisection to 1e-12 relative).
double student_t_quantile(double p, double dof);

// Two values closer than this, relative to the larger magnitude, are numerically equal: the same
// result up to floating-point rounding (vectorial and plane_fit on three beams differ by 4e-16).
inline constexpr double kRelativeTolerance = 1e-9;
// |a - b| <= kRelativeTolerance * max(|a|, |b|) (so 0 equals only 0); false when either is NaN.
bool numerically_equal(double a, double b) noexcept;

// How the confidence interval of the mean is computed.
enum class Interval {
  student_t,  // mean -+ t(0.5 + c/2, n - 1) s / sqrt(n): may leave the metric's range
  bootstrap,  // percentile interval of the means of kBootstrapResamples resamples: inside [min, max]
};
inline constexpr std::size_t kBootstrapResamples = 10000;
const char* to_string(Interval i) noexcept;

struct Summary {
  std::size_t n = 0;                     // finite values
  double mean = kNaN;                    // NaN when n = 0
  double sd = kNaN;                      // sample standard deviation (n - 1); NaN when n < 2
  double ci_low = kNaN, ci_high = kNaN;  // the interval (see Interval); NaN when n < 2
  Interval interval = Interval::student_t;
};
// Of the finite values (NaN, e.g. a metric a run could not compute, are left out).
Summary summarize(const std::vector<double>& values, double confidence = 0.95, Interval interval = Interval::student_t);

// The bootstrap percentile interval of the mean: kBootstrapResamples resamples of the n values
// with replacement (a fixed-seed generator: the same values give the same interval), the
// (1 - c)/2 and (1 + c)/2 quantiles (linear interpolation) of their means. Needs n >= 2.
std::pair<double, double> bootstrap_mean_interval(const std::vector<double>& finite_values, double confidence);

// Paired t-test of a - b over the pairs where both are finite: t = mean(d) / (sd(d) / sqrt(n)),
// two-sided p = 2 (1 - F(|t|; n - 1)). When every pair is numerically equal (numerically_equal):
// `equal`, t = 0, p = 1 (a rounding difference is no difference). Else with every difference the
// same (sd = 0): p = 0 (the same difference on every seed). NaN p when fewer than 2 pairs.
struct PairedTest {
  std::size_t n = 0;
  double mean_difference = kNaN;
  double t = kNaN;
  double p = kNaN;
  bool equal = false;
};
PairedTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b);

// Holm's step-down adjustment of m p-values (the finite ones; NaN stay NaN): sorted ascending,
// p'_(i) = max_{j <= i} min(1, (m - j + 1) p_(j)), returned in the input's order. Rejecting
// p' < alpha keeps the family-wise error rate at alpha.
std::vector<double> holm_adjusted(const std::vector<double>& p);

}  // namespace mint::experiment
