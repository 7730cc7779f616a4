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
