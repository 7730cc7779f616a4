#include "fault_injector.hpp"

#include <array>

namespace mint::rsi_sim {

std::string_view FaultInjector::next_garbage() {
  static constexpr std::array<std::string_view, 6> kGarbage{
      "<Rob Type=\"KUKA\"><RIst X=\"1\" Y=\"2\"",  // truncated
      "<Rob Type=\"KUKA\"><RIst X=\"nan\" Y=\"0\" Z=\"0\" A=\"0\" B=\"0\" C=\"0\"/><IPOC>1</IPOC></Rob>",
      "<Sen Type=\"ImFree\"><IPOC>1</IPOC></Sen>",  // wrong root
      "\x01\x02\x03 not xml",
      "<Rob Type=\"KUKA\"></Rob>",  // no IPOC
      "<Rob Type=\"KUKA\"><RIst X=\"1\" Y=\"2\" Z=\"3\" A=\"4\" B=\"5\" C=\"6\"><Rob/></RIst><IPOC>1</IPOC></Rob>",
  };
  const std::string_view g = kGarbage[garbage_index_ % kGarbage.size()];
  ++garbage_index_;
  return g;
}

}  // namespace mint::rsi_sim
