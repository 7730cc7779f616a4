// Malformed input: each gets its specific reason, never a crash, never a frame.
#include <mint/rsi/codec.hpp>

#include "sample_packets.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using mint::rsi::RejectReason;
using mint::rsi::samples::kTypicalRob;

RejectReason rob(std::string_view bytes) {
  mint::rsi::RobFrame f;
  return mint::rsi::parse_rob(bytes, f);
}
RejectReason sen(std::string_view bytes) {
  mint::rsi::SenFrame f;
  return mint::rsi::parse_sen(bytes, f);
}

const std::string kRist = "<RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/>";
std::string with_body(const std::string& body) { return "<Rob Type=\"KUKA\">" + body + "</Rob>"; }
// An unknown element nested `levels` deep (below the root).
std::string nested(int levels) {
  std::string s;
  for (int i = 0; i < levels; ++i) s += "<n>";
  for (int i = 0; i < levels; ++i) s += "</n>";
  return s;
}

TEST(RsiReject, EveryProperPrefixIsTruncated) {
  EXPECT_EQ(rob(kTypicalRob.substr(0, 0)), RejectReason::empty);
  for (std::size_t n = 1; n < kTypicalRob.size(); ++n)
    ASSERT_EQ(to_string(rob(kTypicalRob.substr(0, n))), "truncated") << kTypicalRob.substr(0, n);
  EXPECT_EQ(rob(kTypicalRob), RejectReason::accepted);
}

TEST(RsiReject, SizeIsCheckedBeforeParsing) {
  std::string packet(kTypicalRob);
  packet.resize(mint::rsi::kMaxPacketBytes, ' ');  // exactly the cap: still a packet
  EXPECT_EQ(rob(packet), RejectReason::accepted);
  packet.push_back(' ');
  EXPECT_EQ(rob(packet), RejectReason::too_large);
  const std::string datagram_64k(64 * 1024, '<');
  EXPECT_EQ(rob(datagram_64k), RejectReason::too_large);
  EXPECT_EQ(sen(datagram_64k), RejectReason::too_large);
}

struct Case {
  const char* what;
  std::string bytes;
  RejectReason expected;
};

TEST(RsiReject, EachMalformedRobPacketGetsItsReason) {
  const Case cases[] = {
      {"only whitespace", " \n\t", RejectReason::empty},
      {"not XML", "IPOC=1", RejectReason::malformed_xml},
      {"binary", std::string("\x01\x02\xff<Rob>", 7), RejectReason::malformed_xml},
      {"a Sen sent to the PC", "<Sen Type=\"ImFree\"><IPOC>1</IPOC></Sen>", RejectReason::wrong_root},
      {"RSI 2 empty first frame", with_body(""), RejectReason::missing_ipoc},
      {"pose without IPOC", with_body(kRist), RejectReason::missing_ipoc},
      {"IPOC with letters", with_body("<IPOC>12a</IPOC>"), RejectReason::bad_ipoc},
      {"negative IPOC", with_body("<IPOC>-1</IPOC>"), RejectReason::bad_ipoc},
      {"IPOC beyond 64 bits", with_body("<IPOC>18446744073709551616</IPOC>"), RejectReason::bad_ipoc},
      {"two IPOC", with_body("<IPOC>1</IPOC><IPOC>1</IPOC>"), RejectReason::duplicate_element},
      {"two RIst", with_body(kRist + kRist + "<IPOC>1</IPOC>"), RejectReason::duplicate_element},
      {"RIst without C", with_body("<RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\"/><IPOC>1</IPOC>"),
       RejectReason::missing_attribute},
      {"AIPos without A6", with_body("<AIPos A1=\"1\" A2=\"2\" A3=\"3\" A4=\"4\" A5=\"5\"/><IPOC>1</IPOC>"),
       RejectReason::missing_attribute},
      {"X twice", with_body("<RIst X=\"1\" X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::duplicate_attribute},
      {"word for a number", with_body("<RIst X=\"1\" Y=\"two\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::bad_number},
      {"decimal comma", with_body("<RIst X=\"1,5\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::bad_number},
      {"two signs", with_body("<RIst X=\"+-1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::bad_number},
      {"underflow", with_body("<RIst X=\"1e-400\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::bad_number},
      {"NaN", with_body("<RIst X=\"NaN\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::non_finite},
      {"infinity", with_body("<RSol X=\"1\" Y=\"2\" Z=\"3\" A=\"infinity\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::non_finite},
      {"huge finite", with_body("<RIst X=\"1e12\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::number_too_large},
      {"beyond double", with_body("<RIst X=\"1e999\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"/><IPOC>1</IPOC>"),
       RejectReason::number_too_large},
      {"Delay not a count", with_body("<Delay D=\"-1\"/><IPOC>1</IPOC>"), RejectReason::bad_number},
      {"child in RIst", with_body("<RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"><x/></RIst><IPOC>1</IPOC>"),
       RejectReason::nested_garbage},
      {"text in RIst", with_body("<RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\">7</RIst><IPOC>1</IPOC>"),
       RejectReason::nested_garbage},
      {"element in IPOC", with_body("<IPOC>1<b/></IPOC>"), RejectReason::nested_garbage},
      {"text in the root", with_body("garbage<IPOC>1</IPOC>"), RejectReason::nested_garbage},
      {"wrong end tag", with_body("<IPOC>1</IPOX>"), RejectReason::mismatched_tag},
      {"crossed tags in unknown", with_body("<a><b></a></b><IPOC>1</IPOC>"), RejectReason::mismatched_tag},
      {"deep unknown subtree", with_body(nested(20) + "<IPOC>1</IPOC>"), RejectReason::too_deep},
      {"allowed depth", with_body(nested(mint::rsi::kMaxDepth - 1) + "<IPOC>1</IPOC>"), RejectReason::accepted},
      {"second root", with_body("<IPOC>1</IPOC>") + "<Rob/>", RejectReason::trailing_data},
      {"text after root", with_body("<IPOC>1</IPOC>") + "x", RejectReason::trailing_data},
      {"unquoted attribute", with_body("<Delay D=0/><IPOC>1</IPOC>"), RejectReason::malformed_xml},
      {"DOCTYPE", "<!DOCTYPE Rob><Rob><IPOC>1</IPOC></Rob>", RejectReason::malformed_xml},
      {"CDATA", with_body("<IPOC><![CDATA[1]]></IPOC>"), RejectReason::malformed_xml},
      {"Type too long", "<Rob Type=\"" + std::string(40, 'K') + "\"><IPOC>1</IPOC></Rob>", RejectReason::bad_type},
  };
  for (const Case& c : cases) EXPECT_EQ(to_string(rob(c.bytes)), to_string(c.expected)) << c.what;
}

TEST(RsiReject, EachMalformedSenPacketGetsItsReason) {
  const std::string korr = "<RKorr X=\"0\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/>";
  const Case cases[] = {
      {"no Type", "<Sen>" + korr + "<IPOC>1</IPOC></Sen>", RejectReason::bad_type},
      {"a Rob packet", "<Rob Type=\"KUKA\"><IPOC>1</IPOC></Rob>", RejectReason::wrong_root},
      {"Stop is 2", "<Sen Type=\"ImFree\"><Stop>2</Stop><IPOC>1</IPOC></Sen>", RejectReason::bad_flag},
      {"no IPOC", "<Sen Type=\"ImFree\">" + korr + "</Sen>", RejectReason::missing_ipoc},
      {"NaN correction",
       "<Sen Type=\"ImFree\"><RKorr X=\"nan\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/><IPOC>1</IPOC></Sen>",
       RejectReason::non_finite},
      {"two RKorr", "<Sen Type=\"ImFree\">" + korr + korr + "<IPOC>1</IPOC></Sen>", RejectReason::duplicate_element},
  };
  for (const Case& c : cases) EXPECT_EQ(to_string(sen(c.bytes)), to_string(c.expected)) << c.what;
}

}  // namespace
