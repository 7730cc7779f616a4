// The kalman filter plugin: noise reduction against closed forms (steady-state alpha-beta filter
// for constant velocity, first-order filter for constant position), step tracking, invalid
// samples, configuration errors.
#include <mint/sdk/filter.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using namespace mint;
using sdk::DistanceSample;
using sdk::Validity;

constexpr double kDt = 0.012;

DistanceSample valid(double mm, double var) { return DistanceSample{mm, var, 0, Validity::valid}; }

struct Kalman : ::testing::Test {
  mint::testing::PluginHost host;
  sdk::Owned<sdk::Filter> make(const std::string& params, std::size_t channels = 1) {
    auto f = host.make<sdk::Filter>("kalman", params);
    EXPECT_EQ(f->prepare(channels, kDt), sdk::Result::ok);
    return f;
  }
  // std(output) / sigma on a constant signal with white noise, after a warm-up.
  static double noise_ratio(sdk::Filter& f, double sigma, int n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    std::array<DistanceSample, 1> in{}, out{};
    double sum = 0, sum_sq = 0;
    int used = 0;
    for (int k = 0; k < n + 500; ++k) {
      in[0] = valid(50.0 + noise(rng), sigma * sigma);
      EXPECT_EQ(f.update(in, out), sdk::Result::ok);
      if (k < 500) continue;
      const double e = out[0].distance_mm - 50.0;
      sum += e, sum_sq += e * e, ++used;
    }
    return std::sqrt(sum_sq / used - (sum / used) * (sum / used)) / sigma;
  }
};

// Steady-state Kalman filter of the white-acceleration model = the alpha-beta filter with
// tracking index lambda = sigma_a dt^2 / sigma_m (Kalata 1984), whose position noise ratio is
// sqrt((2 a^2 + 2 b - 3 a b) / (a (4 - 2 a - b))).
double alpha_beta_noise_ratio(double sigma_a, double sigma_m, double dt) {
  const double lambda = sigma_a * dt * dt / sigma_m;
  const double r = (4 + lambda - std::sqrt(8 * lambda + lambda * lambda)) / 4;
  const double a = 1 - r * r;
  const double b = 2 * (2 - a) - 4 * std::sqrt(1 - a);
  return std::sqrt((2 * a * a + 2 * b - 3 * a * b) / (a * (4 - 2 * a - b)));
}

// Random walk with rate std sigma_v: q = sigma_v^2 dt^2; steady prior P = (q + sqrt(q^2 + 4 q R))/2,
// gain K = P / (P + R); an exponential filter of gain K passes sqrt(K / (2 - K)) of white noise.
double first_order_noise_ratio(double sigma_v, double sigma_m, double dt) {
  const double q = sigma_v * sigma_v * dt * dt, r = sigma_m * sigma_m;
  const double p = (q + std::sqrt(q * q + 4 * q * r)) / 2;
  const double k = p / (p + r);
  return std::sqrt(k / (2 - k));
}

TEST_F(Kalman, ConstantVelocityNoiseReductionMatchesAlphaBetaClosedForm) {
  const double sigma = 0.25;  // the prototype's Leuze repeatability order (mm)
  for (const double sigma_a : {10.0, 100.0, 1000.0}) {
    auto f = make("{process_noise_mm_per_s2: " + std::to_string(sigma_a) + "}");
    const double measured = noise_ratio(*f, sigma, 100000, 11);
    const double expected = alpha_beta_noise_ratio(sigma_a, sigma, kDt);
    std::printf(
        "kalman constant_velocity sigma_a %6.0f mm/s^2, sigma %.2f mm: std ratio %.4f "
        "(closed form %.4f)\n",
        sigma_a, sigma, measured, expected);
    EXPECT_NEAR(measured / expected, 1.0, 0.02);
    EXPECT_LT(measured, 1.0);
  }
}

TEST_F(Kalman, ConstantPositionNoiseReductionMatchesFirstOrderClosedForm) {
  const double sigma = 0.25;
  for (const double sigma_v : {1.0, 10.0, 100.0}) {
    auto f = make("{model: constant_position, process_noise_mm_per_s: " + std::to_string(sigma_v) + "}");
    const double measured = noise_ratio(*f, sigma, 100000, 12);
    const double expected = first_order_noise_ratio(sigma_v, sigma, kDt);
    std::printf(
        "kalman constant_position sigma_v %6.1f mm/s, sigma %.2f mm: std ratio %.4f "
        "(closed form %.4f)\n",
        sigma_v, sigma, measured, expected);
    EXPECT_NEAR(measured / expected, 1.0, 0.02);
  }
}

TEST_F(Kalman, MeasurementVarianceOverrideChangesTheGain) {
  // Samples claim sigma 0.25 mm but the override says 0.025 mm: less smoothing, as computed.
  auto f = make("{model: constant_position, process_noise_mm_per_s: 10, measurement_variance_mm2: 0.000625}");
  const double measured = noise_ratio(*f, 0.25, 100000, 13);
  EXPECT_NEAR(measured / first_order_noise_ratio(10, 0.025, kDt), 1.0, 0.02);
}

// Cycles until a 1 mm step is within 1 %; peak beyond the step in %.
void step_response(sdk::Filter& f, int& settle_cycles, double& overshoot_pct, int& rise_cycles) {
  std::array<DistanceSample, 1> in{}, out{};
  in[0] = valid(50.0, 0.01);
  for (int k = 0; k < 200; ++k) f.update(in, out);
  in[0] = valid(51.0, 0.01);
  double peak = 0;
  settle_cycles = -1;
  int t10 = -1, t90 = -1;
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(f.update(in, out), sdk::Result::ok);
    const double y = out[0].distance_mm - 50.0;
    peak = std::max(peak, y);
    if (t10 < 0 && y >= 0.1) t10 = k;
    if (t90 < 0 && y >= 0.9) t90 = k;
    if (std::abs(y - 1.0) > 0.01) settle_cycles = -1;
    else if (settle_cycles < 0) settle_cycles = k;
  }
  overshoot_pct = 100.0 * (peak - 1.0);
  rise_cycles = t90 - t10;
}

TEST_F(Kalman, StepTracking) {
  int settle = 0, rise = 0;
  double overshoot = 0;
  auto cv = make("{process_noise_mm_per_s2: 100}");
  step_response(*cv, settle, overshoot, rise);
  std::printf(
      "kalman cv 100 mm/s^2, sigma 0.1 mm, 1 mm step: rise %d cycles, overshoot %.1f %%, "
      "within 1 %% after %d cycles\n",
      rise, overshoot, settle);
  EXPECT_GE(settle, 0);
  EXPECT_LT(settle, 100);
  EXPECT_GT(overshoot, 1.0);  // the constant-velocity model overshoots a step (documented)
  auto cp = make("{model: constant_position, process_noise_mm_per_s: 10}");
  step_response(*cp, settle, overshoot, rise);
  std::printf(
      "kalman cp 10 mm/s, sigma 0.1 mm, 1 mm step: rise %d cycles, overshoot %.1f %%, "
      "within 1 %% after %d cycles\n",
      rise, overshoot, settle);
  EXPECT_GE(settle, 0);
  EXPECT_LE(overshoot, 1e-9);  // first order: monotone
}

TEST_F(Kalman, TracksARampWithoutLagInConstantVelocity) {
  auto f = make("{process_noise_mm_per_s2: 100}");
  std::array<DistanceSample, 1> in{}, out{};
  const double rate = 10.0;  // mm/s
  for (int k = 0; k < 500; ++k) {
    in[0] = valid(50.0 + rate * kDt * k, 0.01);
    f->update(in, out);
  }
  EXPECT_NEAR(out[0].distance_mm, in[0].distance_mm, 1e-6);
}

TEST_F(Kalman, InvalidSamplesPredictOnlyAndComeOutInvalid) {
  auto f = make("{process_noise_mm_per_s2: 100}", 2);
  std::array<DistanceSample, 2> in{valid(50.0, 0.01), valid(60.0, 0.01)}, out{};
  for (int k = 0; k < 100; ++k) f->update(in, out);
  const double before = out[0].variance_mm2;
  in[0] = DistanceSample{sdk::kNaN, sdk::kNaN, 0, Validity::above_range};
  ASSERT_EQ(f->update(in, out), sdk::Result::ok);
  EXPECT_EQ(out[0].status, Validity::above_range);  // the reason passes through
  EXPECT_TRUE(std::isnan(out[0].distance_mm));
  EXPECT_TRUE(out[1].valid());
  // one missing sample only predicts: when data returns the state was kept, not restarted,
  // and the uncertainty grew meanwhile (the next output's variance is above the restart value
  // of a fresh channel only if it had been restarted; here it stays below the sample's).
  in[0] = valid(50.0, 0.01);
  f->update(in, out);
  EXPECT_TRUE(out[0].valid());
  EXPECT_NEAR(out[0].distance_mm, 50.0, 1e-9);
  EXPECT_LT(out[0].variance_mm2, 0.01);
  EXPECT_GT(out[0].variance_mm2, before * 0.999);
  // a 'valid' status with a NaN distance is a fault, never a value
  in[0] = DistanceSample{sdk::kNaN, 0.01, 0, Validity::valid};
  f->update(in, out);
  EXPECT_EQ(out[0].status, Validity::fault);
}

TEST_F(Kalman, CoastsOnlyForTheConfiguredCyclesThenRestarts) {
  auto f = make("{process_noise_mm_per_s2: 100, max_coast_cycles: 2, reset_after_invalid_cycles: 4}");
  std::array<DistanceSample, 1> in{}, out{};
  for (int k = 0; k < 300; ++k) {  // ramp at 5 mm/s
    in[0] = valid(50.0 + 5.0 * kDt * k, 0.01);
    f->update(in, out);
  }
  const double last = out[0].distance_mm;
  in[0] = DistanceSample{sdk::kNaN, sdk::kNaN, 0, Validity::no_signal};
  for (int k = 1; k <= 2; ++k) {
    f->update(in, out);
    EXPECT_TRUE(out[0].valid()) << "coast cycle " << k;
    EXPECT_NEAR(out[0].distance_mm, last + 5.0 * kDt * k, 1e-3);  // the prediction continues the ramp
  }
  f->update(in, out);
  EXPECT_FALSE(out[0].valid());
  f->update(in, out);  // 4th invalid: the channel restarts
  in[0] = valid(80.0, 0.01);
  f->update(in, out);
  EXPECT_TRUE(out[0].valid());
  EXPECT_EQ(out[0].distance_mm, 80.0);  // restarted from the sample itself
  EXPECT_EQ(out[0].variance_mm2, 0.01);
}

TEST_F(Kalman, SampleWithoutVarianceIsRefusedUnlessOverridden) {
  auto f = make("{}");
  std::array<DistanceSample, 1> in{DistanceSample{50.0, sdk::kNaN, 0, Validity::valid}}, out{};
  const int events_before = host.events.count;
  EXPECT_EQ(f->update(in, out), sdk::Result::invalid_input);
  EXPECT_EQ(out[0].status, Validity::fault);
  EXPECT_EQ(f->update(in, out), sdk::Result::invalid_input);
  EXPECT_EQ(host.events.count, events_before + 1);  // reported once, not every cycle
  auto g = make("{measurement_variance_mm2: 0.01}");
  EXPECT_EQ(g->update(in, out), sdk::Result::ok);
  EXPECT_TRUE(out[0].valid());
}

TEST_F(Kalman, ConfigurationErrorsNameTheKey) {
  auto expect_error = [&](const std::string& params, const std::string& key) {
    try {
      host.make<sdk::Filter>("kalman", params);
      ADD_FAILURE() << "accepted " << params;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expect_error("{model: constant_acceleration}", "model");
  expect_error("{process_noise_mm_per_s: 3}", "process_noise_mm_per_s");
  expect_error("{model: constant_position, process_noise_mm_per_s2: 3}", "process_noise_mm_per_s2");
  expect_error("{max_coast_cycles: 5, reset_after_invalid_cycles: 3}", "reset_after_invalid_cycles");
  expect_error("{process_noise_mm_per_s2: -1}", "process_noise_mm_per_s2");
}

}  // namespace
