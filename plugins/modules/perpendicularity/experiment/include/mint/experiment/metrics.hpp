#pragma once
// The experiment's metrics, defined once (docs/metrics.md restates each definition).
// Everything works on sampled time series (time in s, value in deg); NaN samples are skipped.
#include <cstddef>
#include <limits>
#include <vector>

namespace mint::experiment {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Series {
  std::vector<double> t, y;  // same length; t strictly increasing
};

// How the pattern's holds and steps are found in the target signals.
struct StepDetection {
  double change_eps_deg = 1e-3;  // a target sample differing from the previous by more is "moving"
  double merge_gap_s = 0.5;      // moving samples closer than this belong to one transition (ramps)
  double min_step_deg = 0.25;    // smaller changes of an axis are not steps of that axis
};

// A hold of the pattern: samples [begin, end) during which no target moves. `transition_begin`
// is the first moving sample of the transition that led into it (== begin for a pure step, and
// for the first hold).
struct Hold {
  std::size_t transition_begin = 0, begin = 0, end = 0;
};

// A step of one axis's target between two consecutive holds.
struct TargetStep {
  std::size_t hold = 0;            // index of the hold the step leads into
  std::size_t begin = 0, end = 0;  // samples analysed: transition start to the end of that hold
  double t0 = 0.0;                 // time of the transition's first moving sample
  double from = 0.0, to = 0.0;     // target value before and after
};

// Holds of all `targets` together (a change of any target ends a hold). Samples where a target
// is NaN belong to no hold.
std::vector<Hold> detect_holds(const std::vector<double>& t, const std::vector<const std::vector<double>*>& targets,
                               const StepDetection& options = {});

// The steps of one target between the given holds (|to - from| >= min_step_deg).
std::vector<TargetStep> detect_steps(const Series& target, const std::vector<Hold>& holds,
                                     const StepDetection& options = {});

// One step's response, on the noise-free response (the true module orientation of the world).
// With r0 = the response at the step's first valid sample (where it starts) and
// p(t) = (response(t) - r0) / (to - r0):
//   judged only when the response has at least half of the target's step (to - from) to go
//     in the step's direction; otherwise rise time and overshoot are NaN.
//   rise time: from p first reaching 0.1 to p first reaching 0.9 (crossings interpolated
//     linearly between samples); NaN if p never reaches 0.9 in the hold (e.g. a dead zone).
//   overshoot: (max p - 1) * 100, at least 0, over the transient: from the 90 % crossing t90
//     to t90 + 3 (t90 - t0); NaN without a rise.
//   settling time: from t0 until |error| enters the tolerance band for the last time in the hold
//     (interpolated); 0 if it never leaves the band, NaN if it is outside at the end of the hold.
struct StepResponse {
  double rise_time_s = kNaN;
  double overshoot_pct = kNaN;
  double settling_time_s = kNaN;
};
StepResponse analyse_step(const Series& response, const Series& error, const TargetStep& step, double tolerance_deg);

// Static error of one hold: |error| over the hold's last `window_s` seconds.
struct HoldError {
  double mean_abs = kNaN;   // mean |error| over the window
  double max_abs = kNaN;    // max |error| over the window
  double mean = kNaN;       // signed mean error over the window
  std::size_t samples = 0;  // 0 when the hold is shorter than the window or has no valid sample
};
HoldError hold_error(const Series& error, const Hold& hold, double window_s);

// Sample indices of a hold's last `window_s` seconds: [first, hold.end); first == hold.end when
// the hold is shorter than the window.
std::size_t window_begin(const std::vector<double>& t, const Hold& hold, double window_s);

// Noise: the pooled standard deviation of `estimate` about each window's own mean, over the last
// `window_s` of every hold (steady state): sqrt(sum (x - mean_w)^2 / sum (n_w - 1)).
double steady_noise_std(const Series& estimate, const std::vector<Hold>& holds, double window_s);

// Tracking error over the whole run.
struct TrackingError {
  double mean = kNaN, rms = kNaN, max_abs = kNaN;
  std::size_t samples = 0;
};
TrackingError tracking_error(const Series& error);

// a - b sample by sample (same time base).
Series difference(const Series& a, const Series& b);

// Median and maximum of the finite values; NaN when there are none.
double median_of(std::vector<double> values);
double max_of(const std::vector<double>& values);
double percentile_of(std::vector<double> values, double p);  // p in [0, 100], nearest rank

}  // namespace mint::experiment
