#pragma once
// Statistics over replicates (seeds) of one variant: mean, standard deviation, the Student-t 95 %
// confidence interval of the mean, and the paired t-test between two variants on common seeds.
// docs/metrics.md "Over seeds" states the same definitions.
#include <cstddef>
#include <vector>

#include <mint/experiment/metrics.hpp>

namespace mint::experiment {

// Student's t distribution with `dof` degrees of freedom (dof > 0): P(T <= t).
double student_t_cdf(double t, double dof);
// Its quantile: the t with student_t_cdf(t, dof) = p, 0 < p < 1 (bisection to 1e-12 relative).
double student_t_quantile(double p, double dof);

struct Summary {
  std::size_t n = 0;                     // finite values
  double mean = kNaN;                    // NaN when n = 0
  double sd = kNaN;                      // sample standard deviation (n - 1); NaN when n < 2
  double ci_low = kNaN, ci_high = kNaN;  // mean -+ t(0.975, n-1) std / sqrt(n); NaN when n < 2
};
// Of the finite values (NaN, e.g. a metric a run could not compute, are left out).
Summary summarize(const std::vector<double>& values, double confidence = 0.95);

// Paired t-test of a - b over the pairs where both are finite: t = mean(d) / (sd(d) / sqrt(n)),
// two-sided p = 2 (1 - F(|t|; n - 1)). With every difference equal (sd = 0): p = 1 when they are 0,
// else p = 0 (the difference is the same on every seed). NaN p when fewer than 2 pairs.
struct PairedTest {
  std::size_t n = 0;
  double mean_difference = kNaN;
  double t = kNaN;
  double p = kNaN;
};
PairedTest paired_t_test(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace mint::experiment
