// The datasheet model: noise statistics, quantisation and scaling round trips, response time,
// linearity, out-of-range signalling per output kind, determinism.
#include <mint/sensor_model/datasheet_model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace mint;
using sensor_model::DatasheetModel;
using sensor_model::Figures;
using sensor_model::OutputStage;

namespace {

constexpr sdk::TimeNs kPeriod = 12'000'000;

Figures clean(double near, double far) { return Figures{near, far, 0.0, 0.0, 0.0, 0.0}; }

struct Stats {
  double mean = 0, std = 0;
};

Stats stats_of(DatasheetModel& m, double true_mm, int n) {
  double sum = 0, sum2 = 0;
  int valid = 0;
  for (int i = 0; i < n; ++i) {
    const auto r = m.step(true_mm, kPeriod);
    if (!std::isfinite(r.distance_mm)) continue;
    ++valid;
    sum += r.distance_mm;
    sum2 += r.distance_mm * r.distance_mm;
  }
  EXPECT_EQ(valid, n);
  Stats s;
  s.mean = sum / valid;
  s.std = std::sqrt((sum2 - valid * s.mean * s.mean) / (valid - 1));
  return s;
}

}  // namespace

TEST(DatasheetModel, NoiseStdMatchesTheRepeatabilityOver1e5Samples) {
  Figures f = clean(20.0, 500.0);
  f.noise_std_mm = 0.254;
  DatasheetModel m(f, sensor_model::voltage_0_10(0.01, 0), 11);
  const Stats s = stats_of(m, 200.0, 100000);
  EXPECT_NEAR(s.std, 0.254, 0.02 * 0.254);
  EXPECT_NEAR(s.mean, 200.0, 4.0 * 0.254 / std::sqrt(1e5));  // unbiased (no linearity error)
}

TEST(DatasheetModel, VarianceIncludesBothQuantisationSteps) {
  Figures f = clean(50.0, 400.0);
  f.noise_std_mm = 0.3;  // both steps below sigma: the uniform-error approximation holds
  f.resolution_mm = 0.1;
  DatasheetModel m(f, sensor_model::voltage_0_10(0.01, 12), 5);
  const double lsb_mm = 350.0 / 4096.0;
  EXPECT_NEAR(m.output_lsb_mm(), lsb_mm, 1e-12);
  EXPECT_NEAR(m.variance_mm2(), 0.09 + (0.01 + lsb_mm * lsb_mm) / 12.0, 1e-12);
  const Stats s = stats_of(m, 222.2, 100000);
  EXPECT_NEAR(s.std * s.std, m.variance_mm2(), 0.02 * m.variance_mm2());
}

TEST(DatasheetModel, VoltageScalingRoundTripShowsTheAdcStep) {
  // 0-10 V over 50..400 mm, a 12-bit input: readings lie on a grid of 350/4096 mm and within
  // half a step of the truth.
  DatasheetModel m(clean(50.0, 400.0), sensor_model::voltage_0_10(0.01, 12), 1);
  const double step_v = 10.0 / 4096.0, step_mm = 350.0 / 4096.0;
  for (double d = 51.0; d < 399.0; d += 3.7) {
    m.reset();
    const auto r = m.step(d, 0);
    ASSERT_EQ(r.status, sdk::Validity::valid) << d;
    EXPECT_NEAR(r.signal, 10.0 * (d - 50.0) / 350.0, step_v / 2 + 1e-12);
    EXPECT_NEAR(std::remainder(r.signal, step_v), 0.0, 1e-9) << "the signal is a whole ADC code";
    EXPECT_NEAR(r.distance_mm, d, step_mm / 2 + 1e-9);
    EXPECT_NEAR(m.signal_from_mm(m.mm_from_signal(r.signal)), r.signal, 1e-12);
  }
}

TEST(DatasheetModel, CurrentScalingFourToTwentyMilliamps) {
  DatasheetModel m(clean(20.0, 500.0), sensor_model::current_4_20_ne43(0), 1);
  EXPECT_DOUBLE_EQ(m.signal_from_mm(20.0), 4.0);
  EXPECT_DOUBLE_EQ(m.signal_from_mm(500.0), 20.0);
  EXPECT_DOUBLE_EQ(m.signal_from_mm(260.0), 12.0);
  const auto r = m.step(260.0, 0);
  EXPECT_EQ(r.status, sdk::Validity::valid);
  EXPECT_NEAR(r.signal, 12.0, 1e-12);
  EXPECT_NEAR(r.distance_mm, 260.0, 1e-9);
}

TEST(DatasheetModel, DigitalCountsAreWholeMicrometres) {
  DatasheetModel m(clean(50.0, 110.0), sensor_model::digital_counts(0.001, 50.0, 110.0, 0x7FFFFFFF), 1);
  const auto r = m.step(80.12345, 0);
  EXPECT_EQ(r.status, sdk::Validity::valid);
  EXPECT_DOUBLE_EQ(r.signal, 80123.0);
  EXPECT_NEAR(r.distance_mm, 80.123, 1e-9);
  EXPECT_NEAR(m.output_lsb_mm(), 0.001, 1e-15);
}

TEST(DatasheetModel, ResolutionQuantisesFromTheNearEnd) {
  Figures f = clean(20.0, 500.0);
  f.resolution_mm = 0.1;
  DatasheetModel m(f, sensor_model::current_4_20_ne43(0), 1);
  EXPECT_NEAR(m.step(123.456, 0).distance_mm, 123.5, 1e-9);
  m.reset();
  EXPECT_NEAR(m.step(123.449, 0).distance_mm, 123.4, 1e-9);
}

TEST(DatasheetModel, StepResponseReaches63PercentAfterTheTimeConstant) {
  Figures f = clean(20.0, 500.0);
  f.response_time_ms = 24.0;  // two 12 ms cycles
  DatasheetModel m(f, sensor_model::current_4_20_ne43(0), 1);
  EXPECT_NEAR(m.step(100.0, 0).distance_mm, 100.0, 1e-9);  // starts settled
  m.step(110.0, kPeriod);
  const double after_tau = m.step(110.0, kPeriod).distance_mm;
  EXPECT_NEAR((after_tau - 100.0) / 10.0, 1.0 - std::exp(-1.0), 1e-9);
  EXPECT_GT((after_tau - 100.0) / 10.0, 0.63);
  for (int i = 0; i < 40; ++i) m.step(110.0, kPeriod);
  EXPECT_NEAR(m.step(110.0, kPeriod).distance_mm, 110.0, 1e-6);
  // Time steps of different length: alpha follows the actual dt.
  EXPECT_NEAR(m.response_alpha(24'000'000), 1.0 - std::exp(-1.0), 1e-15);
}

TEST(DatasheetModel, LinearityErrorIsASmoothSineOverTheRange) {
  Figures f = clean(50.0, 400.0);
  f.linearity_mm = 3.5;
  DatasheetModel m(f, sensor_model::voltage_0_10(0.01, 0), 1);
  EXPECT_NEAR(m.linearity_error_mm(50.0), 0.0, 1e-12);
  EXPECT_NEAR(m.linearity_error_mm(137.5), 3.5, 1e-12);  // a quarter of the range
  EXPECT_NEAR(m.linearity_error_mm(225.0), 0.0, 1e-12);
  EXPECT_NEAR(m.linearity_error_mm(312.5), -3.5, 1e-12);
  EXPECT_NEAR(m.step(137.5, 0).distance_mm, 141.0, 1e-9);
}

TEST(DatasheetModel, OutOfRangeIsAStatusNeverAClampedDistance) {
  for (const OutputStage& out : {sensor_model::voltage_0_10(0.01, 16), sensor_model::current_4_20_ne43(16),
                                 sensor_model::digital_counts(0.001, 20.0, 500.0, 0x7FFFFFFF)}) {
    SCOPED_TRACE(sensor_model::to_string(out.kind));
    DatasheetModel m(clean(20.0, 500.0), out, 1);
    auto below = m.step(10.0, kPeriod);
    EXPECT_EQ(below.status, sdk::Validity::below_range);
    EXPECT_TRUE(std::isnan(below.distance_mm));
    EXPECT_NEAR(below.signal, out.below_level, out.lsb);
    auto above = m.step(600.0, kPeriod);
    EXPECT_EQ(above.status, sdk::Validity::above_range);
    EXPECT_TRUE(std::isnan(above.distance_mm));
    auto none = m.step(sdk::kNaN, kPeriod);
    EXPECT_EQ(none.status, sdk::Validity::above_range) << "no target reads as beyond the range";
    EXPECT_TRUE(std::isnan(none.variance_mm2));
  }
}

TEST(DatasheetModel, CurrentOutputFlagsNe43Levels) {
  const OutputStage out = sensor_model::current_4_20_ne43(0);
  DatasheetModel m(clean(20.0, 500.0), out, 1);
  EXPECT_DOUBLE_EQ(m.step(10.0, 0).signal, 3.8);
  EXPECT_DOUBLE_EQ(m.step(900.0, 0).signal, 21.0);
  // A noisy reading just below the near end still decodes (3.9 mA < signal < 4 mA): a real
  // measurement, not the vendor's out-of-range signal.
  Figures f = clean(20.0, 500.0);
  f.linearity_mm = 0.0;
  DatasheetModel n(f, out, 1);
  EXPECT_NEAR(n.mm_from_signal(3.95), 20.0 - 0.05 * 30.0, 1e-12);
}

TEST(DatasheetModel, VoltageRailsAreTheOutOfRangeSignal) {
  // A 0-10 V output cannot go below 0 V: a noisy reading below the near end saturates at the
  // rail and reads below_range. With the rail tolerance of 0.01 V (0.35 mm over 350 mm / 10 V)
  // a target exactly at the near end reads valid with probability P(z > 0.35 / sigma).
  Figures f = clean(50.0, 400.0);
  f.noise_std_mm = 1.0;
  DatasheetModel m(f, sensor_model::voltage_0_10(0.01, 16), 3);
  const int n = 20000;
  int below = 0, valid = 0;
  for (int i = 0; i < n; ++i) {
    const auto r = m.step(50.0, kPeriod);
    if (r.status == sdk::Validity::below_range) ++below;
    if (r.status == sdk::Validity::valid) {
      ++valid;
      EXPECT_GT(r.signal, 0.01);
    }
  }
  const double p_valid = 0.5 * std::erfc(0.35 / std::sqrt(2.0));
  EXPECT_NEAR(static_cast<double>(valid) / n, p_valid, 0.015);
  EXPECT_EQ(below + valid, n);
}

TEST(DatasheetModel, TargetReturningAfterOutOfRangeStartsAFreshResponse) {
  Figures f = clean(20.0, 500.0);
  f.response_time_ms = 100.0;
  DatasheetModel m(f, sensor_model::current_4_20_ne43(0), 1);
  m.step(100.0, 0);
  m.step(900.0, kPeriod);
  EXPECT_NEAR(m.step(300.0, kPeriod).distance_mm, 300.0, 1e-9);
}

TEST(DatasheetModel, SameSeedSameNoiseOtherSeedOtherNoise) {
  Figures f = clean(20.0, 500.0);
  f.noise_std_mm = 0.25;
  DatasheetModel a(f, sensor_model::current_4_20_ne43(16), 99);
  DatasheetModel b(f, sensor_model::current_4_20_ne43(16), 99);
  DatasheetModel c(f, sensor_model::current_4_20_ne43(16), 100);
  int differ = 0;
  for (int i = 0; i < 100; ++i) {
    const double va = a.step(200.0, kPeriod).distance_mm;
    EXPECT_EQ(va, b.step(200.0, kPeriod).distance_mm);
    if (va != c.step(200.0, kPeriod).distance_mm) ++differ;
  }
  EXPECT_GT(differ, 90);
}

TEST(DatasheetModel, RejectsInconsistentFigures) {
  EXPECT_THROW(DatasheetModel(clean(100.0, 100.0), sensor_model::voltage_0_10(0.01, 16), 1), std::invalid_argument);
  Figures f = clean(10.0, 100.0);
  f.noise_std_mm = -1.0;
  EXPECT_THROW(DatasheetModel(f, sensor_model::voltage_0_10(0.01, 16), 1), std::invalid_argument);
}

TEST(DatasheetModel, RepeatabilityAsStatedBecomesOneSigma) {
  using mint::sensor_model::one_sigma;
  using mint::sensor_model::Repeatability;
  static_assert(one_sigma(0.02, Repeatability::two_sigma) == 0.01);  // usable in a constexpr table
  EXPECT_EQ(one_sigma(0.01, Repeatability::one_sigma), 0.01);
  EXPECT_EQ(one_sigma(0.03, Repeatability::three_sigma), 0.01);
  EXPECT_EQ(one_sigma(0.06, Repeatability::peak_to_peak), 0.01);
}
