#include <mint/experiment/objective.hpp>

#include <mint/experiment/grid_comparison.hpp>
#include <mint/experiment/run_metrics.hpp>
#include <mint/sdk/names.hpp>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace mint::experiment {

namespace {

bool is_name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.'; }

// The key without its axis component: "static_error_deg.rx.max" -> "static_error_deg.max".
std::string without_axis(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream in(key);
  for (std::string p; std::getline(in, p, '.');) parts.push_back(p);
  std::string out;
  bool dropped = false;
  for (const auto& p : parts) {
    if (!dropped && (p == "rx" || p == "ry")) {
      dropped = true;
      continue;
    }
    out += (out.empty() ? "" : ".") + p;
  }
  return dropped ? out : std::string();
}

[[noreturn]] void fail(const std::string& text, std::size_t pos, const std::string& why) {
  throw std::invalid_argument("--objective \"" + text + "\": column " + std::to_string(pos + 1) + ": " + why);
}

const double* lookup(const FlatMetrics& m, const std::string& key) {
  for (const auto& [k, v] : m)
    if (k == key) return &v;
  return nullptr;
}

double scale_of(double limit) { return std::abs(limit) > 0.0 ? std::abs(limit) : 1.0; }

}  // namespace

const std::vector<std::string>& metrics_json_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& [key, value] : flatten_metrics_json(metrics_json(RunMetrics{}).dump(), "metrics.json")) {
      (void)value;
      k.push_back(key);
    }
    return k;
  }();
  return keys;
}

std::vector<std::string> objective_metric_names(const std::vector<std::string>& keys) {
  std::vector<std::string> names;
  auto add = [&](const std::string& n) {
    if (!n.empty() && std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  };
  for (const auto& k : keys) {
    if (is_bookkeeping_key(k)) continue;
    add(without_axis(k));
    add(k);
  }
  return names;
}

Objective parse_objective(const std::string& text, const std::vector<std::string>& keys) {
  Objective obj;
  obj.text = text;
  const std::vector<std::string> names = objective_metric_names(keys);
  std::size_t pos = 0;
  const std::size_t n = text.size();
  auto skip_spaces = [&] {
    while (pos < n && std::isspace(static_cast<unsigned char>(text[pos]))) ++pos;
  };
  while (true) {
    skip_spaces();
    const std::size_t item_start = pos;
    if (pos >= n && obj.constraints.empty())
      fail(text, 0, "empty objective: expected METRIC<=NUMBER or METRIC>=NUMBER, separated by ','");
    if (pos >= n || text[pos] == ',') fail(text, pos, "empty constraint: expected METRIC<=NUMBER or METRIC>=NUMBER");
    Constraint c;
    c.column = pos + 1;
    while (pos < n && is_name_char(text[pos])) ++pos;
    c.metric = text.substr(item_start, pos - item_start);
    if (c.metric.empty()) fail(text, pos, std::string("expected a metric name, got '") + text[pos] + "'");
    if (is_bookkeeping_key(c.metric))
      fail(text, item_start,
           "'" + c.metric + "' describes the machine or the run's length, not the loop: not an objective");
    if (std::find(names.begin(), names.end(), c.metric) == names.end()) {
      const std::optional<std::string> best = sdk::nearest_name(c.metric, names);
      fail(text, item_start,
           "unknown metric '" + c.metric + "'" +
               (best ? " (did you mean " + *best + "?)" : " (the metrics of metrics.json: docs/metrics.md)"));
    }
    for (const auto& k : keys)
      if (!is_bookkeeping_key(k) && (k == c.metric || without_axis(k) == c.metric)) c.keys.push_back(k);
    skip_spaces();
    if (pos + 1 < n && text[pos] == '<' && text[pos + 1] == '=') c.bound = Bound::at_most;
    else if (pos + 1 < n && text[pos] == '>' && text[pos + 1] == '=') c.bound = Bound::at_least;
    else if (pos < n && (text[pos] == '<' || text[pos] == '>'))
      fail(text, pos,
           std::string("'") + text[pos] + "' is not an operator: use '" + text[pos] +
               "=' (a bound holds with equality)");
    else if (pos < n && text[pos] == '=') fail(text, pos, "'=' is not an operator: use '<=' or '>='");
    else
      fail(text, pos,
           "expected '<=' or '>=' after '" + c.metric + "'" +
               (pos < n ? std::string(", got '") + text[pos] + "'" : std::string(", got the end")));
    pos += 2;
    skip_spaces();
    const std::size_t num_pos = pos;
    std::size_t num_end = pos;
    while (num_end < n && text[num_end] != ',' && !std::isspace(static_cast<unsigned char>(text[num_end]))) ++num_end;
    const std::string number = text.substr(num_pos, num_end - num_pos);
    if (number.empty())
      fail(text, num_pos, std::string("expected a number after '") + (c.bound == Bound::at_most ? "<=" : ">=") + "'");
    char* end = nullptr;
    errno = 0;
    c.limit = std::strtod(number.c_str(), &end);
    if (end != number.c_str() + number.size() || errno == ERANGE || !std::isfinite(c.limit))
      fail(text, num_pos, "'" + number + "' is not a number");
    pos = num_end;
    skip_spaces();
    c.text = text.substr(item_start, pos - item_start);
    while (!c.text.empty() && std::isspace(static_cast<unsigned char>(c.text.back()))) c.text.pop_back();
    obj.constraints.push_back(std::move(c));
    if (pos >= n) break;
    if (text[pos] != ',') fail(text, pos, std::string("expected ',' or the end, got '") + text[pos] + "'");
    ++pos;
  }
  return obj;
}

ObjectiveResult evaluate_objective(const Objective& objective, const std::vector<FlatMetrics>& seeds, SeedFold fold) {
  ObjectiveResult r;
  double penalty = 0.0, goal = 0.0;
  r.feasible = true;
  for (std::size_t i = 0; i < objective.constraints.size(); ++i) {
    const Constraint& c = objective.constraints[i];
    const bool at_most = c.bound == Bound::at_most;
    ConstraintResult cr;
    std::string missing_key = c.keys.empty() || seeds.empty() ? "(no run)" : "";
    for (const auto& key : c.keys) {
      double folded = kNaN, sum = 0.0;
      std::size_t count = 0, absent = 0;
      for (const auto& run : seeds) {
        const double* p = lookup(run, key);
        const double v = p ? *p : kNaN;
        if (!std::isfinite(v)) {
          ++absent;
          continue;
        }
        sum += v;
        ++count;
        if (std::isnan(folded) || (at_most ? v > folded : v < folded)) folded = v;
      }
      if (fold == SeedFold::mean) folded = count > 0 ? sum / static_cast<double>(count) : kNaN;
      if (std::isnan(folded) || (fold == SeedFold::worst && absent > 0)) {
        if (missing_key.empty()) missing_key = key;
        continue;
      }
      if (cr.key.empty() || (at_most ? folded > cr.value : folded < cr.value)) {
        cr.value = folded;
        cr.key = key;
      }
    }
    const bool missing = !missing_key.empty();
    if (missing) cr.key = missing_key;
    const double scale = scale_of(c.limit);
    if (missing) {
      cr.value = kNaN;
      cr.violation = kMissingViolation;
    } else {
      cr.violation = std::max(0.0, at_most ? cr.value - c.limit : c.limit - cr.value) / scale;
    }
    cr.satisfied = !missing && cr.violation == 0.0;
    r.feasible = r.feasible && cr.satisfied;
    penalty += cr.violation;
    if (i == 0 && !missing) goal = (at_most ? cr.value : -cr.value) / scale;
    r.constraints.push_back(cr);
  }
  r.value = kPenaltyWeight * penalty + goal;
  return r;
}

bool better(const ObjectiveResult& a, const ObjectiveResult& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (std::isnan(b.value)) return !std::isnan(a.value);
  return a.value < b.value;
}

}  // namespace mint::experiment
