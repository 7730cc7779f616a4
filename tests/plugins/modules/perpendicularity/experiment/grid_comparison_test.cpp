// The comparison over seeds: units and directions, identical variants, ranking with a paired test.
#include <gtest/gtest.h>

#include <mint/experiment/grid_comparison.hpp>

#include <cmath>
#include <tuple>

using namespace mint::experiment;

namespace {
VariantRuns variant(const std::string& name, const std::vector<double>& within, const std::vector<double>& rise) {
  VariantRuns v;
  v.name = name;
  for (std::size_t i = 0; i < within.size(); ++i) {
    v.seeds.push_back(i + 1);
    v.runs.push_back({{"within_tolerance_pct", within[i]}, {"rise_time_ms.rx", rise[i]}, {"wall_time_s", 0.1 * i}});
  }
  return v;
}
}  // namespace

TEST(GridComparison, UnitsAndDirections) {
  EXPECT_EQ(metric_info("rise_time_ms.rx").unit, "ms");
  EXPECT_EQ(metric_info("rise_time_ms.rx").better, Better::lower);
  EXPECT_EQ(metric_info("within_tolerance_pct").unit, "%");
  EXPECT_EQ(metric_info("within_tolerance_pct").better, Better::higher);
  EXPECT_EQ(metric_info("static_error_deg.ry.max").unit, "°");
  EXPECT_EQ(metric_info("tracking_error_deg.rx.mean").better, Better::closer_to_zero);
  EXPECT_EQ(metric_info("tracking_error_deg.rx.rms").better, Better::lower);
  EXPECT_TRUE(is_bookkeeping_key("wall_time_s"));
  EXPECT_TRUE(is_bookkeeping_key("cycle_us.p99"));
  for (const auto& k : compared_metric_keys()) EXPECT_FALSE(is_bookkeeping_key(k)) << k;
}

TEST(GridComparison, IdenticalVariantsAreFlaggedTimingIgnored) {
  const std::vector<VariantRuns> v{variant("a", {90, 95}, {80, 82}), variant("b", {90, 95}, {80, 82}),
                                   variant("c", {90, 96}, {80, 82})};
  const auto groups = identical_groups(v);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0].variants, (std::vector<std::size_t>{0, 1}));
  EXPECT_TRUE(groups[0].exact);
  const std::string md = grid_comparison_markdown(v, {});
  EXPECT_NE(md.find("## Identical variants"), std::string::npos);
  EXPECT_NE(md.find("- `a` `b`"), std::string::npos);
  EXPECT_EQ(md.find("wall_time_s"), std::string::npos);
}

TEST(GridComparison, RankingWithPairedTest) {
  // b is better than a by 5 on every seed (significant), c by 1 +- noise (not).
  const std::vector<VariantRuns> v{variant("a", {90, 92, 94, 96}, {80, 80, 80, 80}),
                                   variant("b", {95, 97, 99, 101}, {80, 80, 80, 80}),
                                   variant("c", {96, 91, 100, 95}, {80, 80, 80, 80})};
  const auto rows = rank_variants(v, "within_tolerance_pct");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].variant, 1u);  // b: mean 98
  EXPECT_EQ(rows[1].variant, 2u);  // c: mean 95.5
  EXPECT_EQ(rows[2].variant, 0u);  // a: mean 93
  EXPECT_DOUBLE_EQ(rows[0].summary.mean, 98.0);
  EXPECT_FALSE(rows[1].significant);
  EXPECT_TRUE(rows[2].significant);
  EXPECT_DOUBLE_EQ(rows[2].vs_best.mean_difference, -5.0);
  EXPECT_DOUBLE_EQ(rows[2].vs_best.p, 0.0);
  // Holm over m = 2: the smaller p doubled, the larger kept (not below the first).
  EXPECT_DOUBLE_EQ(rows[2].p_holm, 0.0);
  EXPECT_DOUBLE_EQ(rows[1].p_holm, std::max(rows[1].vs_best.p, 0.0));
  GridComparisonOptions o;
  o.rank = "within_tolerance_pct";
  const std::string md = grid_comparison_markdown(v, o);
  EXPECT_NE(md.find("## Ranking by within_tolerance_pct (%), higher is better"), std::string::npos);
  EXPECT_NE(md.find("p corrected for the 2 comparisons with the best by Holm's step-down method"), std::string::npos);
  EXPECT_NE(md.find("| p | p (Holm) | significant |"), std::string::npos) << md;
  // A percentage's interval stays inside the values (the t interval was [93.89, 102.1]: above 100 %).
  EXPECT_GE(rows[0].summary.ci_low, 95.0);
  EXPECT_LE(rows[0].summary.ci_high, 101.0);
  EXPECT_EQ(rows[0].summary.interval, Interval::bootstrap);
  const std::string csv = grid_comparison_csv(v);
  EXPECT_NE(csv.find("b,within_tolerance_pct,%,higher,4,98,2.5819889,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",ci95_low,ci95_high,interval\n"), std::string::npos) << csv;
}

TEST(GridComparison, SignedMeansKeepTheStudentInterval) {
  EXPECT_FALSE(metric_info("tracking_error_deg.rx.mean").non_negative);
  EXPECT_TRUE(metric_info("rise_time_ms.ry").non_negative);
  EXPECT_TRUE(metric_info("tracking_error_deg.rx.max_abs").non_negative);
  const Summary s = summarize_metric("tracking_error_deg.rx.mean", {1, 2, 3, 4, 5});
  EXPECT_EQ(s.interval, Interval::student_t);
  EXPECT_NEAR(s.ci_low, 3.0 - 2.7764451051977 * std::sqrt(2.5) / std::sqrt(5.0), 1e-6);
  // pi's rise time: 420 +- 422 ms with Student t, low -2.5 ms; the bootstrap's low is >= 0.
  EXPECT_GE(summarize_metric("rise_time_ms.ry", {0, 0, 1260, 0, 840, 420, 0, 0, 1680, 0}).ci_low, 0.0);
}

TEST(GridComparison, NearIdenticalVariantsAreEqualNotSignificant) {
  // vectorial and plane_fit with three beams: the same plane up to 4.4e-16.
  VariantRuns a = variant("vectorial", {90, 92, 94, 96}, {80, 81, 82, 83});
  VariantRuns b = a;
  b.name = "plane_fit";
  for (auto& r : b.runs)
    for (auto& kv : r) kv.second = std::nextafter(kv.second, 1e9);
  const std::vector<VariantRuns> v{a, b};
  const auto groups = identical_groups(v);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_FALSE(groups[0].exact);
  const auto rows = rank_variants(v, "rise_time_ms.rx");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[1].vs_best.equal);
  EXPECT_FALSE(rows[1].significant);
  GridComparisonOptions o;
  o.rank = "rise_time_ms.rx";
  const std::string md = grid_comparison_markdown(v, o);
  EXPECT_NE(md.find("| no (equal) |"), std::string::npos) << md;
  EXPECT_NE(md.find("- `vectorial` `plane_fit` (equal to a relative 1e-9, not bit for bit)"), std::string::npos) << md;
}

TEST(GridComparison, FailedVariantsStayMarkedWithTheirError) {
  VariantRuns bad;
  bad.name = "gain=-1";
  bad.failed.push_back({3, "x.yaml:4:9: gain: must be > 0"});
  const std::vector<VariantRuns> v{variant("a", {90, 95}, {80, 82}), variant("b", {91, 96}, {81, 83}), bad};
  GridComparisonOptions o;
  o.rank = "within_tolerance_pct";
  const std::string md = grid_comparison_markdown(v, o);
  EXPECT_NE(md.find("## Failed runs"), std::string::npos) << md;
  EXPECT_NE(md.find("| gain=-1 | 3 | x.yaml:4:9: gain: must be > 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 3 | gain=-1 | failed |"), std::string::npos) << md;
  EXPECT_NE(
      md.find("| within_tolerance_pct | % | higher | 92.5 [90, 95] (s 3.536) | 93.5 [91, 96] (s 3.536) | failed |"),
      std::string::npos)
      << md;
}

TEST(GridComparison, RunsCsvHoldsSeventeenDigits) {
  VariantRuns a = variant("a", {1.0 / 3.0}, {80});
  const std::string csv = grid_runs_csv({a});
  EXPECT_NE(csv.find("0.33333333333333331"), std::string::npos) << csv;
}

TEST(GridComparison, IntervalFigureYAxisFromTheData) {
  // Values 0..5 with an interval reaching 5: padded by 8 % of the span a side; a metric that
  // cannot be negative is cut at 0, a signed one is not.
  IntervalRow r;
  r.mean = 2.5;
  r.low = 0.5;
  r.high = 5.0;
  r.values = {0.0, 5.0};
  auto [lo, hi] = interval_y_range({r}, true);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 5.4);
  std::tie(lo, hi) = interval_y_range({r}, false);
  EXPECT_DOUBLE_EQ(lo, -0.4);
  // Far from zero the axis does not reach down to it: 100..110 -> 99.2..110.8.
  IntervalRow far;
  far.mean = 105;
  far.values = {100, 110};
  std::tie(lo, hi) = interval_y_range({far}, true);
  EXPECT_DOUBLE_EQ(lo, 99.2);
  EXPECT_DOUBLE_EQ(hi, 110.8);
}
