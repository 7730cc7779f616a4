// Statistics over seeds against closed forms.
#include <gtest/gtest.h>

#include <mint/experiment/stats.hpp>

#include <cmath>

using namespace mint::experiment;

TEST(Stats, StudentTQuantilesMatchClosedForms) {
  const double pi = std::acos(-1.0);
  // One degree of freedom (Cauchy): t = tan(pi (p - 1/2)).
  EXPECT_NEAR(student_t_quantile(0.975, 1), std::tan(pi * 0.475), 1e-9);
  // Two: t = (2p - 1) sqrt(2 / (1 - (2p - 1)^2)).
  EXPECT_NEAR(student_t_quantile(0.975, 2), 0.95 * std::sqrt(2.0 / (1.0 - 0.95 * 0.95)), 1e-9);
  // Tables: t(0.975, 4) = 2.776445, t(0.975, 30) = 2.042272; symmetric.
  EXPECT_NEAR(student_t_quantile(0.975, 4), 2.7764451, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.0422725, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.025, 4), -2.7764451, 1e-6);
  EXPECT_DOUBLE_EQ(student_t_cdf(0.0, 3), 0.5);
  // Cauchy CDF: 1/2 + atan(t)/pi.
  EXPECT_NEAR(student_t_cdf(1.7, 1), 0.5 + std::atan(1.7) / pi, 1e-12);
}

TEST(Stats, ConfidenceIntervalOfAKnownSample) {
  // 1, 2, 3, 4, 5: mean 3, s = sqrt(2.5), half-width t(0.975, 4) s / sqrt(5).
  const Summary s = summarize({1, 2, 3, 4, 5});
  EXPECT_EQ(s.n, 5u);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_NEAR(s.sd, std::sqrt(2.5), 1e-12);
  const double half = 2.7764451051977 * std::sqrt(2.5) / std::sqrt(5.0);
  EXPECT_NEAR(s.ci_low, 3.0 - half, 1e-6);
  EXPECT_NEAR(s.ci_high, 3.0 + half, 1e-6);
  // Two values a, b: CI = mean -+ tan(0.475 pi) |a - b| / 2 (s = |a - b| / sqrt 2, n = 2).
  const Summary two = summarize({10.0, 12.0, std::nan("")});
  EXPECT_EQ(two.n, 2u);
  EXPECT_NEAR(two.ci_high - two.mean, std::tan(std::acos(-1.0) * 0.475) * 1.0, 1e-9);
  // One value: a mean, no interval.
  const Summary one = summarize({4.0});
  EXPECT_DOUBLE_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.ci_low));
}

TEST(Stats, PairedTTest) {
  // Differences 1, 2, 3: t = 2 / (1 / sqrt 3) = 2 sqrt 3, p = 2 (1 - F(2 sqrt 3; 2)).
  const PairedTest r = paired_t_test({2, 4, 6}, {1, 2, 3});
  EXPECT_EQ(r.n, 3u);
  EXPECT_DOUBLE_EQ(r.mean_difference, 2.0);
  EXPECT_NEAR(r.t, 2.0 * std::sqrt(3.0), 1e-12);
  // nu = 2: F(t) = 1/2 + t / (2 sqrt(2 + t^2)) -> p = 1 - t / sqrt(2 + t^2).
  EXPECT_NEAR(r.p, 1.0 - r.t / std::sqrt(2.0 + r.t * r.t), 1e-10);
  // The same difference on every seed: certain; no difference: p = 1; pairs with NaN left out.
  EXPECT_DOUBLE_EQ(paired_t_test({2, 3, 4}, {1, 2, 3}).p, 0.0);
  EXPECT_DOUBLE_EQ(paired_t_test({1, 2}, {1, 2}).p, 1.0);
  EXPECT_EQ(paired_t_test({1, std::nan(""), 3}, {0, 1, 1}).n, 2u);
  EXPECT_TRUE(std::isnan(paired_t_test({1}, {2}).p));
}

TEST(Stats, NumericalToleranceIsRelative1e9) {
  EXPECT_TRUE(numerically_equal(0.1, 0.1 + 4.4e-16));
  EXPECT_TRUE(numerically_equal(1e6, 1e6 * (1 + 0.9e-9)));
  EXPECT_FALSE(numerically_equal(1e6, 1e6 * (1 + 1.1e-9)));
  EXPECT_TRUE(numerically_equal(0.0, 0.0));
  EXPECT_FALSE(numerically_equal(0.0, 1e-300));
  EXPECT_FALSE(numerically_equal(std::nan(""), std::nan("")));
}

TEST(Stats, EqualRunsAreNotSignificant) {
  // Rounding differences (4.4e-16 on values near 0.1, the same sign on every seed: today's p was
  // 0.02): equal, p = 1. A real difference of 1e-6 relative on each seed stays a difference.
  const std::vector<double> a{0.1, 0.2, 0.3, 0.4};
  std::vector<double> b = a;
  for (auto& x : b) x = std::nextafter(x, 1.0);
  const PairedTest r = paired_t_test(b, a);
  EXPECT_TRUE(r.equal);
  EXPECT_DOUBLE_EQ(r.p, 1.0);
  EXPECT_GT(r.mean_difference, 0.0);
  std::vector<double> c = a;
  for (auto& x : c) x *= 1 + 1e-6;
  EXPECT_FALSE(paired_t_test(c, a).equal);
  EXPECT_LT(paired_t_test(c, a).p, 0.05);
}

TEST(Stats, BootstrapIntervalStaysInsideTheValues) {
  // Two values: the resampled means are a (1/4), (a+b)/2 (1/2), b (1/4), so the 2.5 % and 97.5 %
  // quantiles are a and b exactly.
  const Summary two = summarize({0.0, 840.0}, 0.95, Interval::bootstrap);
  EXPECT_EQ(two.interval, Interval::bootstrap);
  EXPECT_DOUBLE_EQ(two.mean, 420.0);
  EXPECT_DOUBLE_EQ(two.ci_low, 0.0);
  EXPECT_DOUBLE_EQ(two.ci_high, 840.0);
  // Student t goes far below zero for the same values: 420 -+ tan(0.475 pi) * 420.
  EXPECT_NEAR(summarize({0.0, 840.0}).ci_low, 420.0 - std::tan(std::acos(-1.0) * 0.475) * 420.0, 1e-6);
  // A skewed non-negative sample (one seed's long rise): inside [min, max], around the mean.
  const std::vector<double> skewed{5, 6, 5, 7, 6, 5, 1300, 6, 5, 6};
  const Summary s = summarize(skewed, 0.95, Interval::bootstrap);
  EXPECT_GE(s.ci_low, 5.0);
  EXPECT_LT(s.ci_low, s.mean);
  EXPECT_GT(s.ci_high, s.mean);
  EXPECT_LE(s.ci_high, 1300.0);
  EXPECT_LT(summarize(skewed).ci_low, 0.0);  // the t interval: below zero
  // Reproducible; a constant sample has a zero-width interval; one value none.
  const Summary again = summarize(skewed, 0.95, Interval::bootstrap);
  EXPECT_EQ(again.ci_low, s.ci_low);
  EXPECT_EQ(again.ci_high, s.ci_high);
  const Summary flat = summarize({3.0, 3.0, 3.0}, 0.95, Interval::bootstrap);
  EXPECT_DOUBLE_EQ(flat.ci_low, 3.0);
  EXPECT_DOUBLE_EQ(flat.ci_high, 3.0);
  EXPECT_TRUE(std::isnan(summarize({3.0}, 0.95, Interval::bootstrap).ci_low));
}

TEST(Stats, HolmAdjustment) {
  // m = 3: sorted 0.01, 0.03, 0.04 -> 3 * 0.01 = 0.03, max(0.03, 2 * 0.03) = 0.06, max(0.06, 0.04).
  const auto p = holm_adjusted({0.01, 0.04, std::nan(""), 0.03});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0], 0.03);
  EXPECT_DOUBLE_EQ(p[1], 0.06);
  EXPECT_TRUE(std::isnan(p[2]));
  EXPECT_DOUBLE_EQ(p[3], 0.06);
  EXPECT_DOUBLE_EQ(holm_adjusted({0.6, 0.5})[0], 1.0);  // capped at 1
}
