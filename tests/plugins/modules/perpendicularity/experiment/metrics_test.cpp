// The metric definitions on synthetic signals whose answers are known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <mint/experiment/metrics.hpp>
#include <mint/experiment/run_metrics.hpp>

using namespace mint::experiment;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> times(double dt, double duration) {
  std::vector<double> t;
  for (std::size_t k = 0; k * dt <= duration + 1e-12; ++k) t.push_back(static_cast<double>(k) * dt);
  return t;
}

// Target: a value per 5 s hold. Response: `step_response(elapsed)` (0 -> 1) scaled to each step.
struct StepSignals {
  Series target, response, error;
};

template <class F>
StepSignals staircase(const std::vector<double>& levels, double hold_s, double dt, F step_response) {
  StepSignals s;
  s.target.t = s.response.t = s.error.t = times(dt, hold_s * static_cast<double>(levels.size()) - dt);
  for (double t : s.target.t) {
    const std::size_t h = std::min(levels.size() - 1, static_cast<std::size_t>(std::floor(t / hold_s + 1e-9)));
    const double tgt = levels[h];
    double resp = levels[0];
    if (h > 0) {
      const double from = levels[h - 1];
      resp = from + (tgt - from) * step_response(t - static_cast<double>(h) * hold_s);
    }
    s.target.y.push_back(tgt);
    s.response.y.push_back(resp);
    s.error.y.push_back(tgt - resp);
  }
  return s;
}

std::vector<TargetStep> steps_of(const StepSignals& s) {
  const auto holds = detect_holds(s.target.t, {&s.target.y});
  return detect_steps(s.target, holds);
}

}  // namespace

TEST(RiseTime, FirstOrderStepIsTauLn9) {
  const double tau = 0.12;
  const auto s = staircase({0.0, 1.0, 0.0, -2.0}, 5.0, 0.001, [&](double e) { return 1.0 - std::exp(-e / tau); });
  const auto steps = steps_of(s);
  ASSERT_EQ(steps.size(), 3u);
  for (const auto& step : steps) {
    const auto r = analyse_step(s.response, s.error, step, 0.05);
    EXPECT_NEAR(r.rise_time_s, tau * std::log(9.0), 1e-6);
    EXPECT_NEAR(r.overshoot_pct, 0.0, 1e-9);
    // settling: |step| e^{-t/tau} = tol  ->  t = tau ln(|step| / tol)
    EXPECT_NEAR(r.settling_time_s, tau * std::log(std::abs(step.to - step.from) / 0.05), 1e-5);
  }
  EXPECT_DOUBLE_EQ(steps[2].from, 0.0);
  EXPECT_DOUBLE_EQ(steps[2].to, -2.0);
  EXPECT_NEAR(steps[1].t0, 10.0, 1e-9);
}

TEST(RiseTime, SampledEvery12msStillResolvesIt) {
  const double tau = 0.1;  // 263.7 ms rise, the paper's order of magnitude
  const auto s = staircase({0.0, 1.0}, 5.0, 0.012, [&](double e) { return 1.0 - std::exp(-e / tau); });
  const auto steps = steps_of(s);
  ASSERT_EQ(steps.size(), 1u);
  // Linear interpolation between 12 ms samples: error well below one cycle.
  EXPECT_NEAR(analyse_step(s.response, s.error, steps[0], 0.05).rise_time_s, tau * std::log(9.0), 2e-3);
}

TEST(Overshoot, SecondOrderStepMatchesExpOfMinusZetaPi) {
  for (const double zeta : {0.2, 0.4, 0.7}) {
    const double wn = 12.0, wd = wn * std::sqrt(1.0 - zeta * zeta), phi = std::acos(zeta);
    const auto s = staircase({0.0, 1.5, 0.5}, 5.0, 0.0005, [&](double e) {
      return 1.0 - std::exp(-zeta * wn * e) / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * e + phi);
    });
    const auto steps = steps_of(s);
    ASSERT_EQ(steps.size(), 2u);
    const double expected = 100.0 * std::exp(-zeta * kPi / std::sqrt(1.0 - zeta * zeta));
    for (const auto& step : steps)
      EXPECT_NEAR(analyse_step(s.response, s.error, step, 0.05).overshoot_pct, expected, 1e-3) << zeta;
  }
}

TEST(RiseTime, UndefinedWhenTheResponseNeverGetsThereOrMovedFirst) {
  // Dead zone: the response does not follow a step smaller than the band.
  const auto s = staircase({0.0, 0.4}, 5.0, 0.01, [](double) { return 0.0; });
  const auto steps = steps_of(s);
  ASSERT_EQ(steps.size(), 1u);
  const auto r = analyse_step(s.response, s.error, steps[0], 0.5);
  EXPECT_TRUE(std::isnan(r.rise_time_s));
  EXPECT_TRUE(std::isnan(r.overshoot_pct));
  EXPECT_DOUBLE_EQ(r.settling_time_s, 0.0);  // it never left the band
  // Outside the band until the end of the hold: not settled.
  EXPECT_TRUE(std::isnan(analyse_step(s.response, s.error, steps[0], 0.3).settling_time_s));
  // Response already at the new value at the step's first sample: no rise to measure.
  const auto early = staircase({0.0, 1.0}, 5.0, 0.01, [](double) { return 1.0; });
  EXPECT_TRUE(std::isnan(analyse_step(early.response, early.error, steps_of(early)[0], 0.5).rise_time_s));
}

TEST(Holds, RampsAreOneTransitionAndStepsStartWhereTheyStart) {
  Series target;
  target.t = times(0.01, 10.0);
  for (double t : target.t) target.y.push_back(t < 2.0 ? 0.0 : t < 2.5 ? 2.0 * (t - 2.0) : 1.0);
  const auto holds = detect_holds(target.t, {&target.y});
  ASSERT_EQ(holds.size(), 2u);
  EXPECT_EQ(holds[0].begin, 0u);
  EXPECT_NEAR(target.t[holds[0].end], 2.01, 1e-9);   // first moving sample
  EXPECT_NEAR(target.t[holds[1].begin], 2.5, 1e-9);  // first sample at the final value
  const auto steps = detect_steps(target, holds);
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_NEAR(steps[0].t0, 2.01, 1e-9);
  EXPECT_DOUBLE_EQ(steps[0].from, 0.0);
  EXPECT_DOUBLE_EQ(steps[0].to, 1.0);
  // A change below min_step_deg is a hold boundary but not a step of that axis.
  Series small{target.t, std::vector<double>(target.t.size(), 0.0)};
  for (std::size_t k = 500; k < small.y.size(); ++k) small.y[k] = 0.1;
  EXPECT_TRUE(detect_steps(small, detect_holds(small.t, {&small.y})).empty());
}

TEST(Noise, PooledStdAboutEachHoldsMeanRecoversSigma) {
  const double sigma = 0.3;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  Series target, estimate;
  target.t = estimate.t = times(0.012, 500.0 - 0.012);
  for (double t : target.t) {
    const double level = std::floor(t / 5.0);  // a different mean in every hold
    target.y.push_back(level);
    estimate.y.push_back(0.5 * level + noise(rng));
  }
  const auto holds = detect_holds(target.t, {&target.y});
  ASSERT_EQ(holds.size(), 100u);
  EXPECT_NEAR(steady_noise_std(estimate, holds, 1.0), sigma, 0.03 * sigma);
  // Without noise the steady state has none, however the levels differ.
  Series clean{target.t, target.y};
  EXPECT_NEAR(steady_noise_std(clean, holds, 1.0), 0.0, 1e-12);
}

TEST(StaticError, DeadZoneLeavesTheKnownResidual) {
  // Steps of 0.3 deg against a 0.5 deg dead zone: the response jumps to the target only when
  // the error exceeds the band, so the holds alternate between 0 and 0.3 deg of error.
  const std::vector<double> levels = {0.0, 0.3, 0.6, 0.9, 1.2, 1.5};
  mint::sdk::CsvColumns run;
  run.names = {"time_s", "tgt", "resp"};
  run.columns.resize(3);
  double resp = 0.0;
  for (double t : times(0.01, 30.0 - 0.01)) {
    const double tgt = levels[static_cast<std::size_t>(std::floor(t / 5.0 + 1e-9))];
    if (std::abs(tgt - resp) > 0.5) resp = tgt;
    run.columns[0].push_back(t);
    run.columns[1].push_back(tgt);
    run.columns[2].push_back(resp);
  }
  ExperimentColumns cols;
  cols.plane_abc = {"", "", ""};
  cols.module_abc = {"", "", ""};
  cols.rx = {"tgt", "resp", "", "", ""};
  cols.ry = {"", "", "", "", ""};
  Tolerances tol;
  tol.rx_deg = 0.5;
  const auto m = compute_metrics(run, cols, tol);
  EXPECT_EQ(m.holds, 6u);
  EXPECT_NEAR(m.rx.static_error_mean_deg, 0.15, 1e-12);
  EXPECT_NEAR(m.rx.static_error_max_deg, 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(m.rx.within_tolerance_pct, 100.0);
  ASSERT_EQ(m.rx.hold_errors.size(), 6u);
  EXPECT_NEAR(m.rx.hold_errors[1].mean, 0.3, 1e-12);  // signed: target above the module
  EXPECT_NEAR(m.rx.hold_errors[2].mean, 0.0, 1e-12);
  tol.rx_deg = 0.25;
  EXPECT_DOUBLE_EQ(compute_metrics(run, cols, tol).rx.within_tolerance_pct, 50.0);
  EXPECT_EQ(m.rx.error_source, "tgt - resp");
}

TEST(TrackingError, MeanRmsMax) {
  const Series e{{0, 1, 2, 3}, {1.0, -1.0, 3.0, std::nan("")}};
  const auto te = tracking_error(e);
  EXPECT_EQ(te.samples, 3u);
  EXPECT_DOUBLE_EQ(te.mean, 1.0);
  EXPECT_DOUBLE_EQ(te.rms, std::sqrt(11.0 / 3.0));
  EXPECT_DOUBLE_EQ(te.max_abs, 3.0);
  EXPECT_DOUBLE_EQ(median_of({3.0, std::nan(""), 1.0, 2.0, 10.0}), 2.5);
  EXPECT_DOUBLE_EQ(percentile_of({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 99.0), 10.0);
  EXPECT_DOUBLE_EQ(percentile_of({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 50.0), 5.0);
}

TEST(RiseTime, MeasuredFromWhereTheResponseStarts) {
  // The response sat 0.3 below the old target (a dead zone's residual) and goes first order to
  // the new one: p runs from that start, so the rise is still tau ln 9 (measured from the old
  // target it would start at p = -0.3 and be longer).
  const double tau = 0.1;
  Series target, response, error;
  target.t = response.t = error.t = times(0.001, 10.0 - 0.001);
  for (double t : target.t) {
    const double tgt = t < 5.0 ? 0.0 : 1.0;
    const double r = t < 5.0 ? -0.3 : 1.0 - 1.3 * std::exp(-(t - 5.0) / tau);
    target.y.push_back(tgt);
    response.y.push_back(r);
    error.y.push_back(tgt - r);
  }
  const auto steps = detect_steps(target, detect_holds(target.t, {&target.y}));
  ASSERT_EQ(steps.size(), 1u);
  const auto r = analyse_step(response, error, steps[0], 0.05);
  EXPECT_NEAR(r.rise_time_s, tau * std::log(9.0), 1e-5);
  EXPECT_NEAR(r.overshoot_pct, 0.0, 1e-9);
}

TEST(Overshoot, ALaterCorrectionInTheHoldIsNotAnOvershoot) {
  // A first-order rise to 1, then 3 s later a jump to 1.4 (a correction noise triggered): the
  // first peak is 1, so no overshoot.
  const auto s = staircase({0.0, 1.0}, 5.0, 0.01, [](double e) { return e < 3.0 ? 1.0 - std::exp(-e / 0.1) : 1.4; });
  const auto r = analyse_step(s.response, s.error, steps_of(s)[0], 0.5);
  EXPECT_NEAR(r.rise_time_s, 0.1 * std::log(9.0), 2e-3);
  EXPECT_NEAR(r.overshoot_pct, 0.0, 1e-6);
}
