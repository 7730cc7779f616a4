// The metric definitions. Each function states its definition in metrics.hpp; docs/metrics.md
// says the same in prose. Crossing times are interpolated linearly between samples so that a
// 12 ms sampling does not quantise a 280 ms rise time to whole cycles.
#include <mint/experiment/metrics.hpp>

#include <algorithm>
#include <cmath>

namespace mint::experiment {
namespace {

bool finite(double v) { return std::isfinite(v); }

// Time at which a linear segment from (t0, v0) to (t1, v1) crosses `level`.
double crossing(double t0, double v0, double t1, double v1, double level) {
  if (v1 == v0) return t1;
  return t0 + (level - v0) / (v1 - v0) * (t1 - t0);
}

}  // namespace

std::vector<Hold> detect_holds(const std::vector<double>& t, const std::vector<const std::vector<double>*>& targets,
                               const StepDetection& options) {
  const std::size_t n = t.size();
  auto valid = [&](std::size_t k) {
    for (const auto* y : targets)
      if (!finite((*y)[k])) return false;
    return true;
  };
  auto moving = [&](std::size_t k) {
    if (!valid(k)) return true;
    if (k == 0) return false;
    if (!valid(k - 1)) return true;
    for (const auto* y : targets)
      if (std::abs((*y)[k] - (*y)[k - 1]) > options.change_eps_deg) return true;
    return false;
  };

  std::vector<Hold> holds;
  std::size_t hold_begin = 0, transition_begin = 0;
  std::size_t k = 0;
  while (k < n) {
    if (!moving(k)) {
      ++k;
      continue;
    }
    // A transition: moving samples, merging those closer than merge_gap_s.
    const std::size_t first = k;
    std::size_t last = k;
    for (std::size_t j = k + 1; j < n && t[j] - t[last] < options.merge_gap_s; ++j)
      if (moving(j)) last = j;
    if (first > hold_begin) holds.push_back({transition_begin, hold_begin, first});
    transition_begin = first;
    hold_begin = valid(last) ? last : last + 1;  // the last moving sample carries the new value
    k = last + 1;
  }
  if (n > hold_begin) holds.push_back({transition_begin, hold_begin, n});
  return holds;
}

std::vector<TargetStep> detect_steps(const Series& target, const std::vector<Hold>& holds,
                                     const StepDetection& options) {
  std::vector<TargetStep> steps;
  for (std::size_t h = 1; h < holds.size(); ++h) {
    const double from = target.y[holds[h - 1].end - 1];
    const double to = target.y[holds[h].begin];
    if (!finite(from) || !finite(to) || std::abs(to - from) < options.min_step_deg) continue;
    const std::size_t begin = holds[h].transition_begin;
    steps.push_back({h, begin, holds[h].end, target.t[begin], from, to});
  }
  return steps;
}

StepResponse analyse_step(const Series& response, const Series& error, const TargetStep& step, double tolerance_deg) {
  StepResponse out;
  const auto& t = response.t;

  // Rise time and overshoot on p(t) = (response(t) - r0) / (to - r0), r0 = the response where it
  // starts (its first valid sample of the step): a response that sat off the old target (a dead
  // zone's residual) is measured over the way it actually has to go.
  double r0 = kNaN;
  for (std::size_t k = step.begin; k < step.end && !finite(r0); ++k) r0 = response.y[k];
  const double delta = step.to - r0;
  double t10 = kNaN, t90 = kNaN;
  std::size_t k90 = step.end;
  std::size_t prev = step.end;
  // Judged when the response still has at least half of the target's step to go, that way (nearer, the
  // figures relative to (to - r0) would blow up).
  const double target_delta = step.to - step.from;
  if (finite(r0) && delta * target_delta > 0.0 && std::abs(delta) >= 0.5 * std::abs(target_delta)) {
    for (std::size_t k = step.begin; k < step.end; ++k) {
      const double r = response.y[k];
      if (!finite(r)) continue;
      const double p = (r - r0) / delta;
      if (!finite(t10) && p >= 0.1) t10 = crossing(t[prev], (response.y[prev] - r0) / delta, t[k], p, 0.1);
      if (finite(t10) && p >= 0.9) {
        t90 = crossing(t[prev], (response.y[prev] - r0) / delta, t[k], p, 0.9);
        k90 = k;
        break;
      }
      prev = k;
    }
  }
  if (finite(t90)) {
    out.rise_time_s = t90 - t10;
    // Overshoot: the peak within the transient, three times as long after the 90 % crossing as
    // the response took to get there, so that a later correction in the same hold (noise
    // crossing a dead zone) is not counted as one.
    const double window_end = t90 + 3.0 * (t90 - step.t0);
    double peak = 1.0;
    for (std::size_t k = k90; k < step.end && t[k] <= window_end; ++k) {
      const double r = response.y[k];
      if (finite(r)) peak = std::max(peak, (r - r0) / delta);
    }
    out.overshoot_pct = (peak - 1.0) * 100.0;
  }

  // Settling time: the last exit from the tolerance band decides.
  std::size_t last_out = step.end, last_valid = step.end, after_out = step.end;
  for (std::size_t k = step.begin; k < step.end; ++k) {
    const double e = error.y[k];
    if (!finite(e)) continue;
    if (std::abs(e) > tolerance_deg) {
      last_out = k;
      after_out = step.end;
    } else if (last_out != step.end && after_out == step.end) {
      after_out = k;
    }
    last_valid = k;
  }
  if (last_valid == step.end) return out;  // no valid error sample
  if (last_out == step.end) {
    out.settling_time_s = 0.0;
  } else if (after_out != step.end) {
    const double tc =
        crossing(t[last_out], std::abs(error.y[last_out]), t[after_out], std::abs(error.y[after_out]), tolerance_deg);
    out.settling_time_s = tc - step.t0;
  }
  return out;
}

std::size_t window_begin(const std::vector<double>& t, const Hold& hold, double window_s) {
  if (hold.end <= hold.begin) return hold.end;
  const double t_end = t[hold.end - 1];
  if (t_end - t[hold.begin] < window_s - 1e-9) return hold.end;  // hold shorter than the window
  std::size_t k = hold.end;
  while (k > hold.begin && t[k - 1] >= t_end - window_s - 1e-9) --k;
  return k;
}

HoldError hold_error(const Series& error, const Hold& hold, double window_s) {
  HoldError out;
  double sum_abs = 0.0, sum = 0.0, max_abs = 0.0;
  std::size_t n = 0;
  for (std::size_t k = window_begin(error.t, hold, window_s); k < hold.end; ++k) {
    const double e = error.y[k];
    if (!finite(e)) continue;
    sum_abs += std::abs(e);
    sum += e;
    max_abs = std::max(max_abs, std::abs(e));
    ++n;
  }
  if (n == 0) return out;
  out.mean_abs = sum_abs / static_cast<double>(n);
  out.mean = sum / static_cast<double>(n);
  out.max_abs = max_abs;
  out.samples = n;
  return out;
}

double steady_noise_std(const Series& estimate, const std::vector<Hold>& holds, double window_s) {
  double squares = 0.0, dof = 0.0;
  for (const auto& h : holds) {
    double sum = 0.0;
    std::size_t n = 0;
    const std::size_t first = window_begin(estimate.t, h, window_s);
    for (std::size_t k = first; k < h.end; ++k)
      if (finite(estimate.y[k])) sum += estimate.y[k], ++n;
    if (n < 2) continue;
    const double mean = sum / static_cast<double>(n);
    for (std::size_t k = first; k < h.end; ++k)
      if (finite(estimate.y[k])) squares += (estimate.y[k] - mean) * (estimate.y[k] - mean);
    dof += static_cast<double>(n - 1);
  }
  return dof > 0.0 ? std::sqrt(squares / dof) : kNaN;
}

TrackingError tracking_error(const Series& error) {
  TrackingError out;
  double sum = 0.0, squares = 0.0, max_abs = 0.0;
  std::size_t n = 0;
  for (const double e : error.y) {
    if (!finite(e)) continue;
    sum += e;
    squares += e * e;
    max_abs = std::max(max_abs, std::abs(e));
    ++n;
  }
  if (n == 0) return out;
  out.mean = sum / static_cast<double>(n);
  out.rms = std::sqrt(squares / static_cast<double>(n));
  out.max_abs = max_abs;
  out.samples = n;
  return out;
}

Series difference(const Series& a, const Series& b) {
  Series out{a.t, std::vector<double>(a.y.size(), kNaN)};
  const std::size_t n = std::min(a.y.size(), b.y.size());
  for (std::size_t k = 0; k < n; ++k) out.y[k] = a.y[k] - b.y[k];
  return out;
}

double median_of(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !finite(v); }), values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

double max_of(const std::vector<double>& values) {
  double m = kNaN;
  for (const double v : values)
    if (finite(v) && (!finite(m) || v > m)) m = v;
  return m;
}

double percentile_of(std::vector<double> values, double p) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !finite(v); }), values.end());
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size()));
  const std::size_t index = rank < 1.0 ? 0 : static_cast<std::size_t>(rank) - 1;
  return values[std::min(index, values.size() - 1)];
}

}  // namespace mint::experiment
