// The comparison over seeds: units and directions, identical variants, ranking with a paired test.
#include <gtest/gtest.h>

#include <mint/experiment/grid_comparison.hpp>

#include <cmath>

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
  const auto groups = identical_variants(v);
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0], (std::vector<std::size_t>{0, 1}));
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
  GridComparisonOptions o;
  o.rank = "within_tolerance_pct";
  const std::string md = grid_comparison_markdown(v, o);
  EXPECT_NE(md.find("## Ranking by within_tolerance_pct (%), higher is better"), std::string::npos);
  EXPECT_NE(md.find("| 1 | b | 98 | [93.89, 102.1] |"), std::string::npos) << md;
  const std::string csv = grid_comparison_csv(v);
  EXPECT_NE(csv.find("b,within_tolerance_pct,%,higher,4,98,2.5819889,93.89"), std::string::npos) << csv;
}
