// DatasheetModel::decode_signal: a wire signal read outside mint becomes a distance or the
// output's out-of-range status, with the same thresholds the model's own receiver uses.
#include <mint/sensor_model/datasheet_model.hpp>

#include <gtest/gtest.h>

#include <cmath>

using namespace mint::sensor_model;
using mint::sdk::Validity;

namespace {
const Figures kLeuze{20.0, 500.0, 0.0, 0.0, 0.0, 0.0};
}

TEST(SignalDecode, CurrentLoopWithNamurLevels) {
  const DatasheetModel m(kLeuze, current_4_20_ne43(16), 1);
  auto r = m.decode_signal(12.0);
  EXPECT_EQ(r.status, Validity::valid);
  EXPECT_DOUBLE_EQ(r.distance_mm, 260.0);
  EXPECT_EQ(r.signal, 12.0);
  EXPECT_GT(r.variance_mm2, 0.0) << "the input's quantisation at least";
  EXPECT_DOUBLE_EQ(m.decode_signal(4.0).distance_mm, 20.0);
  EXPECT_DOUBLE_EQ(m.decode_signal(20.0).distance_mm, 500.0);
  EXPECT_EQ(m.decode_signal(3.8).status, Validity::below_range);
  EXPECT_EQ(m.decode_signal(3.9).status, Validity::below_range) << "at the threshold";
  EXPECT_EQ(m.decode_signal(3.95).status, Validity::valid) << "NE 43: 3.8..4 mA is still measuring (saturating)";
  EXPECT_EQ(m.decode_signal(21.0).status, Validity::above_range);
  EXPECT_EQ(m.decode_signal(20.45).status, Validity::above_range);
  EXPECT_EQ(m.decode_signal(0.0).status, Validity::below_range) << "a broken loop reads 0 mA";
  EXPECT_TRUE(std::isnan(m.decode_signal(21.0).distance_mm));
}

TEST(SignalDecode, VoltageRailsAndNoSignal) {
  const DatasheetModel m(Figures{50.0, 400.0, 0.0, 0.0, 0.0, 0.0}, voltage_0_10(0.01, 16), 1);
  EXPECT_DOUBLE_EQ(m.decode_signal(5.0).distance_mm, 225.0);
  EXPECT_EQ(m.decode_signal(0.0).status, Validity::below_range);
  EXPECT_EQ(m.decode_signal(10.0).status, Validity::above_range);
  EXPECT_EQ(m.decode_signal(10.3).status, Validity::above_range);
  const auto none = m.decode_signal(NAN);
  EXPECT_EQ(none.status, Validity::no_signal);
  EXPECT_TRUE(std::isnan(none.distance_mm));
}

TEST(SignalDecode, DigitalCounts) {
  const DatasheetModel m(Figures{50.0, 110.0, 0.0, 0.0, 0.0, 0.0}, digital_counts(0.001, 50.0, 110.0, 0x7FFFFFFF), 1);
  EXPECT_NEAR(m.decode_signal(80'000.0).distance_mm, 80.0, 1e-12);
  EXPECT_EQ(m.decode_signal(0.0).status, Validity::below_range);
  EXPECT_EQ(m.decode_signal(2147483647.0).status, Validity::above_range);
}
