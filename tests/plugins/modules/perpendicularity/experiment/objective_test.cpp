// `mint tune`'s objective: parsing (good inputs, and every error with its exact message and
// column) and the value a search minimises (penalty, goal, seeds folded).
#include <mint/experiment/objective.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace {

using namespace mint::experiment;

std::string error_of(const std::string& text) {
  try {
    parse_objective(text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Objective, KnowsTheKeysOfMetricsJson) {
  const auto& keys = metrics_json_keys();
  for (const char* k : {"rise_time_ms.rx", "rise_time_ms.ry", "overshoot_pct.rx", "static_error_deg.rx.max",
                        "static_error_deg.ry.mean", "steps.rx.risen", "within_tolerance_pct"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}

TEST(Objective, ParsesTheIssuesObjective) {
  const auto o = parse_objective("rise_time_ms<=60, overshoot_pct<=1, static_error_deg.max<=0.03");
  ASSERT_EQ(o.constraints.size(), 3u);
  EXPECT_EQ(o.constraints[0].metric, "rise_time_ms");
  EXPECT_EQ(o.constraints[0].keys, (std::vector<std::string>{"rise_time_ms.rx", "rise_time_ms.ry"}));
  EXPECT_EQ(o.constraints[0].bound, Bound::at_most);
  EXPECT_EQ(o.constraints[0].limit, 60.0);
  EXPECT_EQ(o.constraints[0].column, 1u);
  EXPECT_EQ(o.constraints[1].text, "overshoot_pct<=1");
  EXPECT_EQ(o.constraints[1].column, 19u);
  EXPECT_EQ(o.constraints[2].keys, (std::vector<std::string>{"static_error_deg.rx.max", "static_error_deg.ry.max"}));
  EXPECT_EQ(o.constraints[2].limit, 0.03);
}

TEST(Objective, OneAxisSpacesAndAtLeast) {
  const auto o = parse_objective("  rise_time_ms.rx <= 45 ,within_tolerance_pct>=99.5,steps.risen >= 1e1");
  ASSERT_EQ(o.constraints.size(), 3u);
  EXPECT_EQ(o.constraints[0].keys, (std::vector<std::string>{"rise_time_ms.rx"}));
  EXPECT_EQ(o.constraints[0].text, "rise_time_ms.rx <= 45");
  EXPECT_EQ(o.constraints[0].column, 3u);
  EXPECT_EQ(o.constraints[1].keys, (std::vector<std::string>{"within_tolerance_pct"}));
  EXPECT_EQ(o.constraints[1].bound, Bound::at_least);
  EXPECT_EQ(o.constraints[2].keys, (std::vector<std::string>{"steps.rx.risen", "steps.ry.risen"}));
  EXPECT_EQ(o.constraints[2].limit, 10.0);
}

TEST(Objective, ErrorsNameTheColumnAndWhy) {
  EXPECT_EQ(error_of("rise_time_ms<=60, rise_tme_ms<=3"),
            "--objective \"rise_time_ms<=60, rise_tme_ms<=3\": column 19: unknown metric 'rise_tme_ms' (did you "
            "mean rise_time_ms?)");
  EXPECT_EQ(error_of("banana<=1"),
            "--objective \"banana<=1\": column 1: unknown metric 'banana' (the metrics of metrics.json: "
            "docs/metrics.md)");
  EXPECT_EQ(error_of("overshoot_pct<1"),
            "--objective \"overshoot_pct<1\": column 14: '<' is not an operator: use '<=' (a bound holds with "
            "equality)");
  EXPECT_EQ(error_of("overshoot_pct=1"),
            "--objective \"overshoot_pct=1\": column 14: '=' is not an operator: use '<=' or '>='");
  EXPECT_EQ(error_of("overshoot_pct"),
            "--objective \"overshoot_pct\": column 14: expected '<=' or '>=' after 'overshoot_pct', got the end");
  EXPECT_EQ(error_of("overshoot_pct<="), "--objective \"overshoot_pct<=\": column 16: expected a number after '<='");
  EXPECT_EQ(error_of("overshoot_pct<=1%"), "--objective \"overshoot_pct<=1%\": column 16: '1%' is not a number");
  EXPECT_EQ(error_of("overshoot_pct<=1 2"),
            "--objective \"overshoot_pct<=1 2\": column 18: expected ',' or the end, got '2'");
  EXPECT_EQ(error_of("overshoot_pct<=1,,rise_time_ms<=2"),
            "--objective \"overshoot_pct<=1,,rise_time_ms<=2\": column 18: empty constraint: expected "
            "METRIC<=NUMBER or METRIC>=NUMBER");
  EXPECT_EQ(error_of("overshoot_pct<=1,"),
            "--objective \"overshoot_pct<=1,\": column 18: empty constraint: expected METRIC<=NUMBER or "
            "METRIC>=NUMBER");
  EXPECT_EQ(error_of("  "),
            "--objective \"  \": column 1: empty objective: expected METRIC<=NUMBER or METRIC>=NUMBER, separated "
            "by ','");
  EXPECT_EQ(error_of("wall_time_s<=3"),
            "--objective \"wall_time_s<=3\": column 1: 'wall_time_s' describes the machine or the run's length, "
            "not the loop: not an objective");
  EXPECT_EQ(error_of("<=3"), "--objective \"<=3\": column 1: expected a metric name, got '<'");
}

FlatMetrics run(double rise_rx, double rise_ry, double overshoot) {
  return {{"rise_time_ms.rx", rise_rx},
          {"rise_time_ms.ry", rise_ry},
          {"overshoot_pct.rx", overshoot},
          {"overshoot_pct.ry", 0.0}};
}

TEST(Objective, FeasibleValueIsTheFirstMetricOverItsBound) {
  const auto o = parse_objective("rise_time_ms<=60, overshoot_pct<=1");
  const auto r = evaluate_objective(o, {run(30, 42, 0.5), run(36, 40, 0.9)});
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.constraints[0].key, "rise_time_ms.ry");  // the worst key over both seeds
  EXPECT_DOUBLE_EQ(r.constraints[0].value, 42.0);
  EXPECT_DOUBLE_EQ(r.constraints[1].value, 0.9);
  EXPECT_DOUBLE_EQ(r.value, 42.0 / 60.0);
  const auto mean = evaluate_objective(o, {run(30, 42, 0.5), run(36, 40, 0.9)}, SeedFold::mean);
  EXPECT_DOUBLE_EQ(mean.constraints[0].value, 41.0);
  EXPECT_DOUBLE_EQ(mean.constraints[1].value, 0.7);
}

TEST(Objective, ViolationsArePenalisedByTheirShareOfTheBound) {
  const auto o = parse_objective("rise_time_ms<=60, overshoot_pct<=1");
  const auto r = evaluate_objective(o, {run(30, 66, 3.0)});
  EXPECT_FALSE(r.feasible);
  EXPECT_DOUBLE_EQ(r.constraints[0].violation, 0.1);
  EXPECT_DOUBLE_EQ(r.constraints[1].violation, 2.0);
  EXPECT_DOUBLE_EQ(r.value, kPenaltyWeight * 2.1 + 66.0 / 60.0);
  // a metric without a value on a seed (no step rose) is a violation of kMissingViolation
  const auto missing = evaluate_objective(o, {run(30, 40, 0.0), run(30, std::nan(""), 0.0)});
  EXPECT_FALSE(missing.feasible);
  EXPECT_EQ(missing.constraints[0].key, "rise_time_ms.ry");
  EXPECT_TRUE(std::isnan(missing.constraints[0].value));
  EXPECT_DOUBLE_EQ(missing.value, kPenaltyWeight * kMissingViolation);
  // a feasible result beats any infeasible one, then the lower value
  EXPECT_TRUE(better(evaluate_objective(o, {run(59, 59, 1)}), r));
  EXPECT_FALSE(better(r, evaluate_objective(o, {run(59, 59, 1)})));
}

TEST(Objective, AtLeastPushesTheMetricUp) {
  const auto o = parse_objective("within_tolerance_pct>=90");
  const auto ok = evaluate_objective(o, {{{"within_tolerance_pct", 99.0}}});
  const auto low = evaluate_objective(o, {{{"within_tolerance_pct", 81.0}}});
  EXPECT_TRUE(ok.feasible);
  EXPECT_DOUBLE_EQ(ok.value, -99.0 / 90.0);
  EXPECT_FALSE(low.feasible);
  EXPECT_DOUBLE_EQ(low.value, kPenaltyWeight * 0.1 - 81.0 / 90.0);
}

}  // namespace
