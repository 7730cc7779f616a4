// The recorder writes numbers through an integer path and a per-column cache of the last text
// (core/src/recorder.cpp). Whatever path a value takes, the text must be exactly what
// std::to_chars(first, last, double) writes (shortest round trip), NaN an empty field.
#include <mint/core/recorder.hpp>

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using mint::core::Recorder;

namespace {

std::string reference(double v) {
  if (std::isnan(v)) return {};
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  EXPECT_EQ(ec, std::errc());
  return std::string(buf, end);
}

std::string fast(double v) {
  char buf[Recorder::kMaxNumberChars];
  return std::string(buf, Recorder::format_number(buf, v));
}

double from_bits(std::uint64_t b) {
  double v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}

}  // namespace

TEST(RecorderFormat, IntegersMatchToCharsIncludingTheScientificCases) {
  // Every integer up to 2e5 (fixed vs "1e+05" switches at 100000), both signs.
  for (int i = -200000; i <= 200000; ++i) ASSERT_EQ(fast(i), reference(i)) << i;
  // Powers of ten and their neighbours up to the integer path's bound (1e15) and beyond it.
  for (int e = 0; e <= 18; ++e) {
    const double p = std::pow(10.0, e);
    for (double v : {p, p - 1, p + 1, 2 * p, 12 * p, 123 * p, 1230 * p, 1234567 * p, -p, -(p + 1), -12 * p})
      ASSERT_EQ(fast(v), reference(v)) << v;
  }
  for (double v : {999999999999999.0, -999999999999999.0, 1e15, -1e15, 9007199254740992.0, 4503599627370497.0})
    EXPECT_EQ(fast(v), reference(v)) << v;
}

TEST(RecorderFormat, SpecialValuesMatchToChars) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fast(0.0), "0");
  EXPECT_EQ(fast(-0.0), "-0");
  EXPECT_EQ(fast(std::numeric_limits<double>::quiet_NaN()), "");
  for (double v : {inf, -inf, std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                   std::numeric_limits<double>::min(), -std::numeric_limits<double>::min(),
                   std::numeric_limits<double>::denorm_min(), -2.2250738585072014e-308, 0.5, -0.5, 1e-7, 0.1})
    EXPECT_EQ(fast(v), reference(v)) << v;
  EXPECT_EQ(fast(-2.2250738585072014e-308).size(), Recorder::kMaxNumberChars);  // the longest text
}

TEST(RecorderFormat, RandomDoublesOfEveryMagnitudeMatchToChars) {
  std::mt19937_64 rng(20171);
  for (int i = 0; i < 200000; ++i) {
    const double v = from_bits(rng());  // any bit pattern: every exponent, NaNs included
    ASSERT_EQ(fast(v), reference(v)) << i;
  }
  std::uniform_real_distribution<double> u(-2000.0, 2000.0);
  for (int i = 0; i < 200000; ++i) {
    const double v = u(rng);
    ASSERT_EQ(fast(v), reference(v)) << v;
    ASSERT_EQ(fast(std::round(v)), reference(std::round(v))) << v;
  }
}

TEST(RecorderFormat, TheRowFormatterWritesWhatAppendRowWritesWhetherAColumnRepeatsOrChanges) {
  // Column 0 changes every row, 1 repeats, 2 alternates between two values, 3 turns NaN and back,
  // 4 flips between 0.0 and -0.0 (same value, different bits: the cache compares bits).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  constexpr std::size_t kWidth = 5;
  Recorder::RowFormatter formatter(kWidth);
  std::vector<char> out(formatter.max_row_chars());
  for (int r = 0; r < 1000; ++r) {
    const double row[kWidth] = {0.012 * r, 3.5000000000001146, r % 2 ? 0.1 : 2.0, r % 7 == 3 ? nan : 1.0 / 3.0,
                                r % 3 ? 0.0 : -0.0};
    std::string expected;
    Recorder::append_row(expected, row, kWidth);
    const std::string got(out.data(), formatter.format(out.data(), row));
    ASSERT_EQ(got, expected) << "row " << r;
    std::string by_reference;
    for (std::size_t i = 0; i < kWidth; ++i) by_reference += (i ? "," : "") + reference(row[i]);
    ASSERT_EQ(got, by_reference) << "row " << r;
  }
}
