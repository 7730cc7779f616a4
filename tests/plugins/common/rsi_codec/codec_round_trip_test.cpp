// The codec reads what controllers write (any order, whitespace, decimals) and writes what they
// read; frames survive format -> parse.
#include <mint/rsi/codec.hpp>

#include "numbers.hpp"  // the codec's private number formatting (src/)
#include "sample_packets.hpp"

#include <gtest/gtest.h>

#include <array>
#include <charconv>
#include <clocale>
#include <cmath>
#include <cstring>
#include <locale>
#include <random>
#include <string>

namespace {

using mint::rsi::RejectReason;
using mint::rsi::RobFrame;
using mint::rsi::SenFrame;

TEST(RsiCodec, ParsesTheTypicalKrc4Packet) {
  RobFrame f;
  ASSERT_EQ(mint::rsi::parse_rob(mint::rsi::samples::kTypicalRob, f), RejectReason::accepted);
  EXPECT_EQ(f.type.view(), "KUKA");
  EXPECT_EQ(f.ipoc, 4208563u);
  EXPECT_EQ(f.delay, 0);
  EXPECT_TRUE(f.has_rist && f.has_rsol && f.has_aipos && f.has_aspos && f.has_delay);
  const std::array<double, 6> rist{1205.3174, -12.4410, 1480.0521, -179.9620, 0.0410, 179.9873};
  const std::array<double, 6> aspos{-0.5930, -91.2291, 97.4115, 0.4410, 63.8259, -0.1570};
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(f.rist[i], rist[i]) << i;  // the same double as the literal: exact
    EXPECT_EQ(f.aspos[i], aspos[i]) << i;
  }
  EXPECT_EQ(f.rsol[0], 1205.3180);
  EXPECT_EQ(f.aipos[5], -0.1571);
}

TEST(RsiCodec, FindsElementsByNameInAnyOrderAndSpacing) {
  const std::string packet =
      "<?xml version=\"1.0\"?>\n<!-- simulator -->\n<Rob TYPE=\"KUKA\">\n"
      "  <IPOC> 17 </IPOC>\n  <Delay D=\"3\" />\n"
      "  <RSol C='6' B='5' A='4' Z='3' Y='2' X='1'/>\n"
      "\t<Tech T21=\"1\"><Sub>x</Sub></Tech>\n"
      "\t<RIst X=\"1.\" Y=\".5\" Z=\"+3\" A=\"-0\" B=\"1e1\" C=\" 6 \"></RIst>\n</Rob>\n";
  RobFrame f;
  ASSERT_EQ(mint::rsi::parse_rob(packet, f), RejectReason::accepted);
  EXPECT_EQ(f.ipoc, 17u);
  EXPECT_EQ(f.delay, 3);
  EXPECT_FALSE(f.has_aipos);
  EXPECT_FALSE(f.has_aspos);
  EXPECT_EQ(f.rsol, (std::array<double, 6>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(f.rist, (std::array<double, 6>{1.0, 0.5, 3.0, 0.0, 10.0, 6.0}));
}

TEST(RsiCodec, WritesTheSenPacketTheControllerExpects) {
  SenFrame f;
  ASSERT_TRUE(f.type.assign("ImFree"));
  f.rkorr = {0.1, 0.0, -0.0, 0.01, -0.02, -1e-9};  // -0 and -1e-9 must not print as "-0.000000"
  f.has_rkorr = true;
  f.has_stop = true;
  f.ipoc = 4208563;
  std::array<char, 512> out{};
  const std::size_t n = mint::rsi::format_sen(f, out);
  EXPECT_EQ(std::string(out.data(), n),
            "<Sen Type=\"ImFree\"><RKorr X=\"0.100000\" Y=\"0.000000\" Z=\"0.000000\" "
            "A=\"0.010000\" B=\"-0.020000\" C=\"0.000000\"/><Stop>0</Stop><IPOC>4208563</IPOC></Sen>");
  f.stop = true;
  f.rkorr = {};
  EXPECT_EQ(std::string(out.data(), mint::rsi::format_sen(f, out, {3, 3})),
            "<Sen Type=\"ImFree\"><RKorr X=\"0.000\" Y=\"0.000\" Z=\"0.000\" A=\"0.000\" "
            "B=\"0.000\" C=\"0.000\"/><Stop>1</Stop><IPOC>4208563</IPOC></Sen>");
}

TEST(RsiCodec, FormattedDecimalsAreThoseOfToChars) {
  // The formatter writes most values from an integer (fast) and near-halves with to_chars: every
  // value must come out as to_chars(fixed, decimals) writes it. 300 000 values over every
  // magnitude up to 1e7 and every precision 0..6, exact halves (1.25 at 1 decimal) included.
  std::mt19937_64 rng(26);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> magnitude(-7, 7);
  SenFrame f;
  ASSERT_TRUE(f.type.assign("ImFree"));
  f.has_rkorr = true;
  std::array<char, 512> out{};
  int compared = 0;
  for (int i = 0; i < 50'000; ++i) {
    const int decimals = i % 7;
    for (auto& v : f.rkorr) v = unit(rng) * std::pow(10.0, magnitude(rng));
    if (i % 10 == 0) f.rkorr[0] = (std::floor(unit(rng) * 1e4) + 0.5) / std::pow(10.0, decimals);  // a half
    const std::size_t n = mint::rsi::format_sen(f, out, {decimals, decimals});
    ASSERT_GT(n, 0u);
    const std::string text(out.data(), n);
    for (std::size_t k = 0; k < 6; ++k) {
      double v = f.rkorr[k];
      if (std::abs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;  // the formatter's "no -0.000"
      char expected[64];
      const auto r = std::to_chars(expected, expected + sizeof expected, v, std::chars_format::fixed, decimals);
      const std::string attribute = std::string(" ") + "XYZABC"[k] + "=\"" + std::string(expected, r.ptr) + "\"";
      ASSERT_NE(text.find(attribute), std::string::npos) << f.rkorr[k] << " at " << decimals << ": " << text;
      ++compared;
    }
  }
  EXPECT_EQ(compared, 300'000);
}

TEST(RsiCodec, RefusesToFormatGarbage) {
  SenFrame f;
  f.type.assign("ImFree");
  f.has_rkorr = true;
  std::array<char, 512> out{};
  f.rkorr[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(mint::rsi::format_sen(f, out), 0u);
  f.rkorr[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(mint::rsi::format_sen(f, out), 0u);
  f.rkorr[2] = 2 * mint::rsi::kMaxAbsValue;
  EXPECT_EQ(mint::rsi::format_sen(f, out), 0u);
  f.rkorr[2] = 0.0;
  std::array<char, 40> small{};
  EXPECT_EQ(mint::rsi::format_sen(f, small), 0u);  // does not fit: nothing, not a prefix
  f.type.assign("Im\"Free");
  EXPECT_EQ(mint::rsi::format_sen(f, out), 0u);
  f.type.assign("");
  EXPECT_EQ(mint::rsi::format_sen(f, out), 0u);  // the controller needs a Type
}

TEST(RsiCodec, RobRoundTripKeepsEveryValueToTheWrittenPrecision) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pos(-3000.0, 3000.0), ang(-180.0, 180.0);
  std::array<char, mint::rsi::kMaxPacketBytes> buffer{};
  for (int trial = 0; trial < 2000; ++trial) {
    RobFrame in;
    in.type.assign("KUKA");
    for (std::size_t i = 0; i < 6; ++i) {
      in.rist[i] = i < 3 ? pos(rng) : ang(rng);
      in.rsol[i] = i < 3 ? pos(rng) : ang(rng);
      in.aipos[i] = ang(rng);
      in.aspos[i] = ang(rng);
    }
    in.has_rist = in.has_rsol = in.has_aipos = in.has_aspos = in.has_delay = true;
    in.delay = trial % 7;
    in.ipoc = 1'000'000'000ull * static_cast<std::uint64_t>(trial) + 12;
    const std::size_t n = mint::rsi::format_rob(in, buffer);
    ASSERT_GT(n, 0u);
    RobFrame out;
    ASSERT_EQ(mint::rsi::parse_rob(std::string_view(buffer.data(), n), out), RejectReason::accepted);
    EXPECT_EQ(out.ipoc, in.ipoc);
    EXPECT_EQ(out.delay, in.delay);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_NEAR(out.rist[i], in.rist[i], 5.0001e-7);
      EXPECT_NEAR(out.rsol[i], in.rsol[i], 5.0001e-7);
      EXPECT_NEAR(out.aipos[i], in.aipos[i], 5.0001e-7);
      EXPECT_NEAR(out.aspos[i], in.aspos[i], 5.0001e-7);
    }
  }
}

TEST(RsiCodec, SenRoundTrip) {
  SenFrame in;
  in.type.assign("ImFree");
  in.rkorr = {0.25, -0.125, 0.5, 0.0625, -0.03125, 0.015625};  // exact in binary and decimal
  in.has_rkorr = in.has_stop = true;
  in.stop = true;
  in.ipoc = 987654321;
  std::array<char, 512> buffer{};
  const std::size_t n = mint::rsi::format_sen(in, buffer);
  SenFrame out;
  ASSERT_EQ(mint::rsi::parse_sen(std::string_view(buffer.data(), n), out), RejectReason::accepted);
  EXPECT_EQ(out.type.view(), "ImFree");
  EXPECT_EQ(out.rkorr, in.rkorr);
  EXPECT_TRUE(out.stop);
  EXPECT_EQ(out.ipoc, 987654321u);
}

// The short-decimal path must give the same double as std::from_chars, digit for digit.
TEST(RsiCodec, ShortDecimalPathEqualsFromChars) {
  std::mt19937_64 rng(7);
  char text[40];
  for (int trial = 0; trial < 200000; ++trial) {
    const int digits = 1 + static_cast<int>(rng() % 15);
    const int point = static_cast<int>(rng() % static_cast<unsigned>(digits + 1));
    int k = 0;
    if (rng() % 2) text[k++] = '-';
    for (int d = 0; d < digits; ++d) {
      if (d == point && d > 0) text[k++] = '.';
      text[k++] = static_cast<char>('0' + rng() % 10);
    }
    const std::string_view s(text, static_cast<std::size_t>(k));
    double fast = 0, reference = 0;
    ASSERT_TRUE(mint::rsi::detail::parse_short_decimal(s, fast)) << s;
    std::from_chars(s.data(), s.data() + s.size(), reference);
    ASSERT_EQ(std::memcmp(&fast, &reference, sizeof fast), 0) << s;
  }
}

// A decimal-comma numpunct: what a naive iostream-based codec would pick up.
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(RsiCodec, NumbersIgnoreTheLocale) {
  const std::locale previous_cpp = std::locale::global(std::locale(std::locale::classic(), new CommaDecimal));
  const char* c_locale = std::setlocale(LC_ALL, nullptr);
  const std::string saved = c_locale ? c_locale : "C";
  std::setlocale(LC_ALL, "de_DE.UTF-8");  // used when installed; the C++ locale above always is
  RobFrame f;
  EXPECT_EQ(mint::rsi::parse_rob(mint::rsi::samples::kTypicalRob, f), RejectReason::accepted);
  EXPECT_EQ(f.rist[0], 1205.3174);
  SenFrame s;
  s.type.assign("ImFree");
  s.has_rkorr = true;
  s.rkorr[0] = 1234.5;
  std::array<char, 512> out{};
  const std::string text(out.data(), mint::rsi::format_sen(s, out));
  std::setlocale(LC_ALL, saved.c_str());
  std::locale::global(previous_cpp);
  EXPECT_NE(text.find("X=\"1234.500000\""), std::string::npos) << text;
}

}  // namespace
