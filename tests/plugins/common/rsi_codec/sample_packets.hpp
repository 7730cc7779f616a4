#pragma once
// Packets shaped like a KR C4's, used by the tests and the benchmark.
#include <string_view>

namespace mint::rsi::samples {

// What a controller with SEND = DEF_RIst, DEF_RSol, DEF_AIPos, DEF_ASPos, DEF_Delay sends.
inline constexpr std::string_view kTypicalRob =
    "<Rob Type=\"KUKA\">"
    "<RIst X=\"1205.3174\" Y=\"-12.4410\" Z=\"1480.0521\" A=\"-179.9620\" B=\"0.0410\" C=\"179.9873\"/>"
    "<RSol X=\"1205.3180\" Y=\"-12.4402\" Z=\"1480.0519\" A=\"-179.9619\" B=\"0.0411\" C=\"179.9871\"/>"
    "<AIPos A1=\"-0.5931\" A2=\"-91.2290\" A3=\"97.4114\" A4=\"0.4410\" A5=\"63.8260\" A6=\"-0.1571\"/>"
    "<ASPos A1=\"-0.5930\" A2=\"-91.2291\" A3=\"97.4115\" A4=\"0.4410\" A5=\"63.8259\" A6=\"-0.1570\"/>"
    "<Delay D=\"0\"/><IPOC>4208563</IPOC></Rob>";

}  // namespace mint::rsi::samples
