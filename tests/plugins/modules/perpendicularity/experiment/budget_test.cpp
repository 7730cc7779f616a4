// Error budget: the paper's printed figures, Eq. 3 against finite differences, Monte Carlo.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <mint/experiment/budget.hpp>
#include <mint/experiment/commands.hpp>

using namespace mint::experiment;

namespace {
constexpr double kPi = 3.14159265358979323846;
double deg(double r) { return r * 180.0 / kPi; }
}  // namespace

TEST(Budget, Eq2GivesThePapersPrintedBounds) {
  const auto proto = compute_budget(prototype_budget_input(), 1, 1000);
  // 85 mm * tan(0.1 deg) = 0.148353 mm: "148.4 um"
  EXPECT_NEAR(proto.eq2_bound_mm * 1000.0, 148.4, 0.05);
  const auto dfp = compute_budget(dfp_budget_input(), 1, 1000);
  EXPECT_NEAR(dfp.eq2_bound_mm * 1000.0, 34.9, 0.05);  // 20 mm * tan(0.1 deg)
  // Wenglor pair 10 + 10 um meets 34.9 um; the prototype's sensors do not meet 148.4 um.
  EXPECT_TRUE(dfp.rx.eq2_ok);
  EXPECT_TRUE(dfp.ry.eq2_ok);
  EXPECT_NEAR(dfp.ry.eq2_sum_mm, 0.020, 1e-12);
  EXPECT_FALSE(proto.rx.eq2_ok);
  EXPECT_FALSE(proto.ry.eq2_ok);
  const std::string text = format_budget(proto);
  EXPECT_NE(text.find("= 148.4 um"), std::string::npos) << text;
  EXPECT_NE(format_budget(dfp).find("= 34.9 um"), std::string::npos);
}

TEST(Budget, PrototypeExpectedAccuracyFromRepeatability) {
  // Square to the surface (s1 = s2 = s3): Eq. 3 reduces to (|ds| + |ds1|) / L.
  const auto r = compute_budget(prototype_budget_input(), 1, 1000);
  EXPECT_NEAR(r.rx.eq3_rad, (0.254 + 0.254) / 85.0, 1e-15);   // 0.342 deg
  EXPECT_NEAR(r.ry.eq3_rad, (0.938 + 0.254) / 100.0, 1e-15);  // 0.683 deg
  EXPECT_NEAR(deg(r.rx.eq3_rad), 0.3424, 1e-4);
  EXPECT_NEAR(deg(r.ry.eq3_rad), 0.6830, 1e-4);
  // Below the paper's +-0.5 and +-0.8 deg: the paper's figures are the more conservative.
  EXPECT_LT(deg(r.rx.eq3_rad), 0.5);
  EXPECT_LT(deg(r.ry.eq3_rad), 0.8);
}

TEST(Budget, Eq3IsTheSumOfAbsolutePartialDerivativesTimesErrors) {
  // At a tilted operating point, compare with central finite differences of atan((s - s1)/L).
  const double L = 100.0, s1 = 98.0, s = 104.5, h = 1e-5;
  const double d_s = (tangent_angle_rad(L, s1, s + h) - tangent_angle_rad(L, s1, s - h)) / (2 * h);
  const double d_s1 = (tangent_angle_rad(L, s1 + h, s) - tangent_angle_rad(L, s1 - h, s)) / (2 * h);
  const double d_L = (tangent_angle_rad(L + h, s1, s) - tangent_angle_rad(L - h, s1, s)) / (2 * h);
  const double ds = 0.3, ds1 = 0.2, dL = 0.5;
  const double numeric = std::abs(d_s) * ds + std::abs(d_s1) * ds1 + std::abs(d_L) * dL;
  EXPECT_NEAR(eq3_rad(L, dL, s1, ds1, s, ds), numeric, 1e-9);
  // Each term alone too.
  EXPECT_NEAR(eq3_rad(L, 0, s1, 0, s, 1.0), std::abs(d_s), 1e-9);
  EXPECT_NEAR(eq3_rad(L, 1.0, s1, 0, s, 0), std::abs(d_L), 1e-9);
}

TEST(Budget, MonteCarloConfirmsTheAnalyticFigures) {
  BudgetInput in = prototype_budget_input();
  in.dL1_mm = 0.3;
  in.dL2_mm = 0.2;
  in.s_mm[1] = 108.0;  // tilted about y, so the length term counts
  in.s_mm[2] = 95.0;
  const auto r = compute_budget(in, 42, 100000);
  for (const auto* a : {&r.rx, &r.ry}) {
    // Gaussian 1-sigma errors: the spread matches the first-order root sum of squares.
    EXPECT_NEAR(a->mc_std_rad, a->rss_sigma_rad, 0.01 * a->rss_sigma_rad) << a->name;
    // Bounded errors: never beyond the exact corner worst case, and close to it...
    EXPECT_LE(a->mc_max_uniform_rad, a->corner_worst_rad * (1 + 1e-12)) << a->name;
    EXPECT_GT(a->mc_max_uniform_rad, 0.9 * a->corner_worst_rad) << a->name;
    // ... which Eq. 3 gives to first order.
    EXPECT_NEAR(a->corner_worst_rad, a->eq3_rad, 0.02 * a->eq3_rad) << a->name;
  }
  // Same seed, same numbers.
  const auto again = compute_budget(in, 42, 100000);
  EXPECT_EQ(again.rx.mc_std_rad, r.rx.mc_std_rad);
  EXPECT_EQ(again.ry.mc_max_uniform_rad, r.ry.mc_max_uniform_rad);
}

TEST(Budget, BadInputIsAClearErrorAndTheCommandReturnsNonZero) {
  BudgetInput in = dfp_budget_input();
  in.L1_mm = 0.0;
  EXPECT_THROW(compute_budget(in, 1, 10), std::invalid_argument);
  std::ostringstream out;
  EXPECT_EQ(budget_command(in, out), 1);
  EXPECT_NE(out.str().find("L1_mm and L2_mm must be > 0"), std::string::npos);
  std::ostringstream ok;
  EXPECT_EQ(budget_command(dfp_budget_input(), ok, 3, 1000), 0);
  EXPECT_NE(ok.str().find("Monte Carlo, 1000 samples, seed 3"), std::string::npos);
}
