#pragma once
// The KUKA RSI XML codec: the controller's <Rob> packet and the PC's <Sen> reply.
//
// Hand-written for the one job: no allocation, no locale, every byte bounded. Elements are found
// by name (any order, any whitespace), unknown elements are skipped, numbers are read by value
// with std::from_chars and written with std::to_chars. Every malformed input returns a
// RejectReason; nothing throws and nothing reads outside the given bytes.
#include <mint/rsi/reject_reason.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace mint::rsi {

// Datagrams larger than this are refused before parsing (real packets are ~400 bytes).
inline constexpr std::size_t kMaxPacketBytes = 4096;
// Deepest element nesting accepted (the root is depth 1); unknown subtrees count too.
inline constexpr int kMaxDepth = 16;
// Largest magnitude accepted for any pose or joint value (mm or deg): well beyond any robot,
// small enough that a formatted value always fits its buffer.
inline constexpr double kMaxAbsValue = 1e7;
// Longest Type attribute kept (KUKA, ImFree, ...).
inline constexpr std::size_t kMaxTypeChars = 31;

// X, Y, Z in mm and A, B, C in degrees (KUKA ABC: R = Rz(A) Ry(B) Rx(C)).
using CartesianValues = std::array<double, 6>;
// A1 .. A6 in degrees.
using AxisValues = std::array<double, 6>;

// A short string stored in place (the Type attribute).
struct TypeName {
  std::array<char, kMaxTypeChars + 1> chars{};
  std::uint8_t size = 0;
  std::string_view view() const noexcept { return {chars.data(), size}; }
  bool assign(std::string_view s) noexcept;  // false when longer than kMaxTypeChars
};

// What the controller sent: which parts were present and their values.
struct RobFrame {
  TypeName type;           // the root's Type/TYPE attribute ("KUKA"); empty when absent
  CartesianValues rist{};  // <RIst>: actual Cartesian pose (FIST)
  CartesianValues rsol{};  // <RSol>: Cartesian setpoint (FSOLL)
  AxisValues aipos{};      // <AIPos>: actual axis angles
  AxisValues aspos{};      // <ASPos>: axis setpoints
  std::int64_t delay = 0;  // <Delay D>: the controller's count of late replies
  std::uint64_t ipoc = 0;  // <IPOC>: the controller's cycle timestamp
  bool has_rist = false, has_rsol = false, has_aipos = false, has_aspos = false;
  bool has_delay = false;
};

// What the PC answers.
struct SenFrame {
  TypeName type;            // must equal the controller's SENTYPE
  CartesianValues rkorr{};  // <RKorr>: X Y Z in mm, A B C in deg
  bool stop = false;        // <Stop>
  std::uint64_t ipoc = 0;   // echo of the packet being answered
  bool has_rkorr = false, has_stop = false;
};

// Parse one datagram. On any rejection `out` holds unspecified values and must not be used.
RejectReason parse_rob(std::string_view bytes, RobFrame& out) noexcept;
RejectReason parse_sen(std::string_view bytes, SenFrame& out) noexcept;

// Decimal places written for each kind of value.
struct FormatPrecision {
  int cartesian = 6;  // mm and deg of poses and corrections
  int axis = 6;       // deg of the joints
};

// Write a frame into `out`; returns the number of bytes written, 0 when `out` is too small or a
// value is not finite or beyond kMaxAbsValue (nothing from garbage goes on the wire).
// A buffer of kMaxPacketBytes always suffices for valid values.
std::size_t format_sen(const SenFrame& frame, std::span<char> out, FormatPrecision precision = {}) noexcept;
std::size_t format_rob(const RobFrame& frame, std::span<char> out, FormatPrecision precision = {}) noexcept;

}  // namespace mint::rsi
