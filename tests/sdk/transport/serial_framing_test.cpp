// The serial protocols' line framing (sdk/src/transport/serial_framing.hpp).
#include <transport/serial_framing.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace mint::sdk::transport;

namespace {

struct Parsed {
  std::vector<double> mm;  // NaN: no object
  int framing_errors = 0;
};

Parsed feed(SerialProtocol p, const std::string& bytes) {
  LineFramer f;
  Parsed out;
  for (char c : bytes) {
    if (!f.feed(c)) {
      if (f.take_overflow()) ++out.framing_errors;
      continue;
    }
    double mm = 0;
    switch (parse_line(p, f.line(), mm)) {
      case LineResult::distance: out.mm.push_back(mm); break;
      case LineResult::no_object: out.mm.push_back(NAN); break;
      case LineResult::framing_error: ++out.framing_errors; break;
    }
  }
  return out;
}

}  // namespace

TEST(SerialFraming, AsciiMmOneNumberPerLineAnyLineEnd) {
  const auto r = feed(SerialProtocol::ascii_mm, "150.25\n149.5\r\n151\r-0.5\n\n");
  ASSERT_EQ(r.mm.size(), 4u);
  EXPECT_EQ(r.mm[0], 150.25);
  EXPECT_EQ(r.mm[1], 149.5);
  EXPECT_EQ(r.mm[2], 151.0);
  EXPECT_EQ(r.mm[3], -0.5);
  EXPECT_EQ(r.framing_errors, 0);
}

TEST(SerialFraming, AsciiMmRejectsWhatIsNotADistance) {
  const auto r = feed(SerialProtocol::ascii_mm, "abc\n12x\nnan\ninf\n0x10\n150.0\n");
  ASSERT_EQ(r.mm.size(), 1u);
  EXPECT_EQ(r.mm[0], 150.0);
  EXPECT_EQ(r.framing_errors, 5);
}

TEST(SerialFraming, AnOverlongLineIsDroppedWholeNotTakenAsItsTail) {
  const std::string longline(100, '1');
  const auto r = feed(SerialProtocol::ascii_mm, longline + "\n42\n");
  ASSERT_EQ(r.mm.size(), 1u);
  EXPECT_EQ(r.mm[0], 42.0);
  EXPECT_EQ(r.framing_errors, 1);
}

TEST(SerialFraming, LeuzeAsciiMillimetresFiveDigitsAndNoObject) {
  const auto r = feed(SerialProtocol::leuze_ascii_mm, "00150\r65535\r01234\r150\r001500\r");
  ASSERT_EQ(r.mm.size(), 3u);
  EXPECT_EQ(r.mm[0], 150.0);
  EXPECT_TRUE(std::isnan(r.mm[1])) << "65535 is the ODSL 30/D's 'no object'";
  EXPECT_EQ(r.mm[2], 1234.0);
  EXPECT_EQ(r.framing_errors, 2) << "3 and 6 digits are not this format";
}

TEST(SerialFraming, LeuzeAsciiTenthsSixDigitsAndNoObject) {
  const auto r = feed(SerialProtocol::leuze_ascii_0p1mm, "001503\r655350\r00150\r");
  ASSERT_EQ(r.mm.size(), 2u);
  EXPECT_NEAR(r.mm[0], 150.3, 1e-12);
  EXPECT_TRUE(std::isnan(r.mm[1]));
  EXPECT_EQ(r.framing_errors, 1);
}

TEST(SerialFraming, ProtocolNames) {
  EXPECT_EQ(parse_serial_protocol("ascii_mm"), SerialProtocol::ascii_mm);
  EXPECT_EQ(parse_serial_protocol("leuze_ascii_mm"), SerialProtocol::leuze_ascii_mm);
  EXPECT_EQ(parse_serial_protocol("leuze_ascii_0.1mm"), SerialProtocol::leuze_ascii_0p1mm);
  EXPECT_FALSE(parse_serial_protocol("leuze_binary_14").has_value());
}
