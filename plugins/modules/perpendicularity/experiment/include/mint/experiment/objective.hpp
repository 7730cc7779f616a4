#pragma once
// `mint tune`'s objective: constraints on metrics.json, `rise_time_ms<=60, overshoot_pct<=1,
// static_error_deg.max<=0.03`, and the one number a search minimises. docs/experiment.md
// "Tuning a loop" states the rules written here.
#include <cstddef>
#include <string>
#include <vector>

#include <mint/experiment/comparison.hpp>

namespace mint::experiment {

enum class Bound { at_most, at_least };  // <=, >=

struct Constraint {
  std::string text;               // as written, trimmed: "rise_time_ms<=60"
  std::string metric;             // as written: "rise_time_ms", "static_error_deg.max", "rise_time_ms.rx"
  std::vector<std::string> keys;  // metrics.json keys it bounds: rise_time_ms.rx, rise_time_ms.ry
  Bound bound = Bound::at_most;
  double limit = 0.0;
  std::size_t column = 0;  // 1-based column of the metric name in the objective text
};

struct Objective {
  std::string text;
  std::vector<Constraint> constraints;  // at least one; the first is also the goal once all hold
};

// The numeric keys of metrics.json (flattened as mint compare does: "static_error_deg.rx.max").
const std::vector<std::string>& metrics_json_keys();

// The names an objective may use for `keys`: each key itself, and the key without its axis
// component ("rx" / "ry"), which stands for both axes. Bookkeeping keys (wall_time_s, cycles,
// ...) are not offered.
std::vector<std::string> objective_metric_names(const std::vector<std::string>& keys);

// Parses "METRIC<=NUMBER, METRIC>=NUMBER, ...". Throws std::invalid_argument with one line,
// `--objective "TEXT": column N: why`, N the 1-based column of the offending character: an
// unknown metric (with the closest name: "did you mean rise_time_ms?"), '<' or '=' instead of
// '<=' / '>=', a missing or malformed number, an empty constraint, text after the number.
Objective parse_objective(const std::string& text, const std::vector<std::string>& keys = metrics_json_keys());

// How a candidate's seeds are folded into one value per key.
enum class SeedFold { worst, mean };

struct ConstraintResult {
  double value = kNaN;     // the constraint's metric over the seeds and its keys (the worst key)
  std::string key;         // which key gave it (rise_time_ms.ry)
  double violation = 0.0;  // normalised: (value - limit) / scale for <=, 0 when it holds
  bool satisfied = false;
};

struct ObjectiveResult {
  double value = kNaN;  // what the search minimises
  bool feasible = false;
  std::vector<ConstraintResult> constraints;  // one per constraint
};

// A metric without a value (no step rose: NaN on a seed with SeedFold::worst, on every seed with
// SeedFold::mean) counts as this violation (ten times its bound).
inline constexpr double kMissingViolation = 10.0;
// The weight of the violations against the goal (see evaluate_objective).
inline constexpr double kPenaltyWeight = 10.0;

// Per key: the seeds folded (worst: max for <=, min for >=; mean: over the seeds with a value);
// per constraint: its worst key. violation_i = max(0, value - limit) / scale for <=,
// max(0, limit - value) / scale for >=, scale = |limit| (1 when the limit is 0).
// value = kPenaltyWeight * sum_i violation_i + goal, goal = value_1 / scale_1 for a first
// constraint <=, -value_1 / scale_1 for >= (0 when it has no value): continuous across the
// feasible boundary, and inside it the first constraint's metric is pushed further.
ObjectiveResult evaluate_objective(const Objective& objective, const std::vector<FlatMetrics>& seeds,
                                   SeedFold fold = SeedFold::worst);

// Lexicographic: a feasible result beats an infeasible one; then the lower value.
bool better(const ObjectiveResult& a, const ObjectiveResult& b);

}  // namespace mint::experiment
