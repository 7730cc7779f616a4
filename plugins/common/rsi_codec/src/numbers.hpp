#pragma once
// Locale-proof number reading for RSI values: std::from_chars, by value (any number of
// decimals), with the reason for every refusal.
#include <mint/rsi/codec.hpp>

#include "xml_scanner.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <system_error>

namespace mint::rsi::detail {

// The values RSI writes ("-179.9620"): sign, at most kMaxShortDigits digits, one optional point.
// Then the digits form an exact integer m < 2^53 and 10^k is exact, so m / 10^k is one correctly
// rounded division: the same double std::from_chars gives (Clinger's fast path).
inline constexpr int kMaxShortDigits = 15;

// The value of such a number from its digits as an integer and the count of them after the point.
inline double short_decimal_value(std::uint64_t mantissa, int fraction_digits, bool negative) noexcept {
  static constexpr double kPow10[kMaxShortDigits + 1] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                         1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  // mantissa < 10^15 < 2^63: converted as a signed integer (one instruction on x86-64), exactly.
  const double v = static_cast<double>(static_cast<std::int64_t>(mantissa)) / kPow10[fraction_digits];  // >= 0
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(v) |
                               (static_cast<std::uint64_t>(negative) << 63));  // the sign bit
}

// Anything else (exponents, long mantissas, nan, inf) returns false and goes to std::from_chars.
inline bool parse_short_decimal(std::string_view s, double& value) noexcept {
  const char* p = s.data();
  const char* const end = p + s.size();
  const bool negative = p != end && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0;
  int fraction_digits = 0;
  bool point = false;
  for (; p != end; ++p) {
    const char c = *p;
    if (c >= '0' && c <= '9') {
      if (++digits > kMaxShortDigits) return false;
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      if (point) ++fraction_digits;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      return false;
    }
  }
  if (digits == 0) return false;
  value = short_decimal_value(mantissa, fraction_digits, negative);
  return true;
}

// A pose or joint value: finite, |v| <= kMaxAbsValue, optional leading '+', surrounding space.
inline RejectReason parse_real(std::string_view text, double& value) noexcept {
  std::string_view s = trim(text);
  if (!s.empty() && s.front() == '+') {
    s.remove_prefix(1);
    if (!s.empty() && (s.front() == '+' || s.front() == '-')) return RejectReason::bad_number;
  }
  if (s.empty()) return RejectReason::bad_number;
  double v = 0.0;
  if (parse_short_decimal(s, v)) {
    if (std::abs(v) > kMaxAbsValue) return RejectReason::number_too_large;
    value = v;
    return RejectReason::accepted;
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    // Overflow is "too large"; underflow (1e-400) is not a value any controller writes.
    const bool negative_exponent = s.find("e-") != std::string_view::npos || s.find("E-") != std::string_view::npos;
    return negative_exponent ? RejectReason::bad_number : RejectReason::number_too_large;
  }
  if (ec != std::errc{} || end != s.data() + s.size()) return RejectReason::bad_number;
  if (!std::isfinite(v)) return RejectReason::non_finite;
  if (std::abs(v) > kMaxAbsValue) return RejectReason::number_too_large;
  value = v;
  return RejectReason::accepted;
}

// An unsigned decimal integer with optional surrounding space; `fail` is the reason to give.
inline RejectReason parse_unsigned(std::string_view text, std::uint64_t& value, RejectReason fail) noexcept {
  const std::string_view s = trim(text);
  if (s.empty() || s.front() < '0' || s.front() > '9') return fail;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v, 10);
  if (ec != std::errc{} || end != s.data() + s.size()) return fail;
  value = v;
  return RejectReason::accepted;
}

}  // namespace mint::rsi::detail
