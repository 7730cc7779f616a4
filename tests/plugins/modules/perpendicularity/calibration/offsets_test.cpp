// Gauge-block offset and gain: closed forms, the repeatability, refusals, the CSV reader.
#include <mint/calibration/offsets.hpp>
#include <mint/calibration/simulate.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace mint::calibration;
using mint::sdk::CsvError;
using mint::sdk::parse_csv;

TEST(Offsets, ExactLineGivesItsInverse) {
  // Reads 0.5 + 1.01·x: the correction is x = (y − 0.5)/1.01 = −0.5/1.01 + y/1.01.
  std::vector<GaugeReading> r;
  for (double x : {60.0, 75.0, 90.0}) r.push_back({"S1", x, 0.5 + 1.01 * x});
  const auto f = fit_offsets(r);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].reading_at_zero_mm, 0.5, 1e-10);
  EXPECT_NEAR(f[0].slope, 1.01, 1e-12);
  EXPECT_NEAR(f[0].offset_mm, -0.5 / 1.01, 1e-10);
  EXPECT_NEAR(f[0].gain, 1.0 / 1.01, 1e-12);
  EXPECT_NEAR(f[0].residual_rms_mm, 0.0, 1e-10);
  EXPECT_EQ(f[0].references, 3u);
  EXPECT_TRUE(std::isnan(f[0].repeatability_mm));  // no reference read twice
}

TEST(Offsets, RepeatabilityIsThePooledStdOfRepeatedReadings) {
  // At each reference the readings are x ± 0.254 (gain 1, no offset): pooled std with 1 dof per
  // pair = sqrt(2·0.254² / 1) = 0.254·sqrt(2); the symmetric pairs leave the line exact.
  std::vector<GaugeReading> r;
  for (double x : {50.0, 100.0, 150.0}) {
    r.push_back({"S1", x, x + 0.254});
    r.push_back({"S1", x, x - 0.254});
  }
  const auto f = fit_offsets(r).at(0);
  EXPECT_NEAR(f.offset_mm, 0.0, 1e-10);
  EXPECT_NEAR(f.gain, 1.0, 1e-12);
  EXPECT_NEAR(f.repeatability_mm, 0.254 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(f.repeatability_dof, 3u);
  // Residuals ±0.254 at 6 points, 2 parameters: sqrt(6·0.254²/4).
  EXPECT_NEAR(f.residual_rms_mm, 0.254 * std::sqrt(1.5), 1e-12);
  EXPECT_FALSE(f.nonlinear_warning);
}

TEST(Offsets, SimulatedPaperSensorsRecoverTheirFigures) {
  // The paper's prototype after calibration: S1, S3 0.254 mm and S2 0.938 mm (1 sigma).
  GaugeSimulation sim;
  sim.sensors = {"S1", "S2", "S3"};
  sim.reading_at_zero_mm = {1.5, -2.0, 0.3};
  sim.slope = {1.02, 0.97, 1.0};
  sim.noise_std_mm = {0.254, 0.938, 0.254};
  sim.references_mm = {200, 250, 300, 350, 400, 450, 500};
  sim.repeats = 200;
  const auto fits = fit_offsets(simulate_gauge_readings(sim));
  ASSERT_EQ(fits.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(fits[i].sensor, sim.sensors[i]);
    EXPECT_NEAR(fits[i].gain, 1.0 / sim.slope[i], 0.002);
    EXPECT_NEAR(fits[i].offset_mm, -sim.reading_at_zero_mm[i] / sim.slope[i], 0.8);
    // 1400 readings: the std estimate is within a few percent; divided by the slope.
    EXPECT_NEAR(fits[i].repeatability_mm, sim.noise_std_mm[i] / sim.slope[i], 0.06 * sim.noise_std_mm[i]);
    EXPECT_NEAR(fits[i].residual_rms_mm, fits[i].repeatability_mm, 0.05 * sim.noise_std_mm[i]);
    EXPECT_FALSE(fits[i].nonlinear_warning);
  }
}

TEST(Offsets, ACurvedSensorIsFlagged) {
  std::vector<GaugeReading> r;
  for (double x : {60.0, 70.0, 80.0, 90.0, 100.0})
    for (double e : {-0.001, 0.001}) r.push_back({"S1", x, x + 0.002 * (x - 80) * (x - 80) / 100 + e});
  EXPECT_TRUE(fit_offsets(r).at(0).nonlinear_warning);
}

TEST(Offsets, OneReferenceIsRefused) {
  std::vector<GaugeReading> r = {{"S2", 80, 80.1}, {"S2", 80, 80.2}, {"S2", 80, 80.0}};
  try {
    fit_offsets(r);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("sensor S2: readings at 1 reference"), std::string::npos) << e.what();
  }
}

TEST(Offsets, CsvRowsAreReadAndErrorsLocated) {
  const auto t = parse_csv("# gauge blocks\nsensor,reference_mm,reading_mm\nS1,60,60.1\nS1,70,\nS1,80,80.2\n", "g.csv");
  const auto r = gauge_readings_from(t);
  ASSERT_EQ(r.size(), 2u);  // the empty reading is skipped
  EXPECT_DOUBLE_EQ(r[1].reading_mm, 80.2);
  try {
    gauge_readings_from(parse_csv("sensor,reference_mm,reading_mm\nS1,60,6o.1\n", "g.csv"));
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()), "g.csv:2:7: column 'reading_mm': expected a finite number, got '6o.1'");
  }
  try {
    gauge_readings_from(parse_csv("sensor,distance\nS1,60\n", "g.csv"));
    FAIL();
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()), "g.csv:1: no column 'reference_mm' (columns: sensor, distance)");
  }
  EXPECT_THROW(parse_csv("a,b\n1,2,3\n", "x.csv"), CsvError);
}
