#include "xml_scanner.hpp"

#include <cstring>

namespace mint::rsi::detail {
namespace {

constexpr bool is_name_start(char c) noexcept {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || c == ':';
}
constexpr bool is_name_char(char c) noexcept {
  return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}

}  // namespace

bool XmlScanner::read_name(std::string_view& name) noexcept {
  const char* begin = p_;
  if (p_ == end_ || !is_name_start(*p_)) return false;
  ++p_;
  while (p_ != end_ && is_name_char(*p_)) ++p_;
  name = std::string_view(begin, static_cast<std::size_t>(p_ - begin));
  return true;
}

RejectReason XmlScanner::skip_until(std::string_view terminator) noexcept {
  while (true) {
    const auto left = static_cast<std::size_t>(end_ - p_);
    if (left < terminator.size()) {
      p_ = end_;
      return RejectReason::truncated;
    }
    const void* hit = std::memchr(p_, terminator.front(), left - terminator.size() + 1);
    if (hit == nullptr) {
      p_ = end_;
      return RejectReason::truncated;
    }
    p_ = static_cast<const char*>(hit);
    if (std::string_view(p_, terminator.size()) == terminator) {
      p_ += terminator.size();
      return RejectReason::accepted;
    }
    ++p_;
  }
}

RejectReason XmlScanner::next(XmlToken& t) noexcept {
  while (true) {
    if (p_ == end_) {
      t.kind = TokenKind::end_of_input;
      return RejectReason::accepted;
    }
    if (*p_ != '<') {
      const char* begin = p_;
      const void* lt = std::memchr(p_, '<', static_cast<std::size_t>(end_ - p_));
      p_ = lt ? static_cast<const char*>(lt) : end_;
      t.kind = TokenKind::text;
      t.text = std::string_view(begin, static_cast<std::size_t>(p_ - begin));
      return RejectReason::accepted;
    }
    // At '<'.
    if (end_ - p_ < 2) return RejectReason::truncated;
    const char c = p_[1];
    if (c == '?') {  // processing instruction or XML declaration: skipped
      p_ += 2;
      if (const auto r = skip_until("?>"); r != RejectReason::accepted) return r;
      continue;
    }
    if (c == '!') {
      if (end_ - p_ < 4) return RejectReason::truncated;
      if (p_[2] == '-' && p_[3] == '-') {
        p_ += 4;
        if (const auto r = skip_until("-->"); r != RejectReason::accepted) return r;
        continue;
      }
      return RejectReason::malformed_xml;  // DOCTYPE, CDATA: not part of RSI, refused
    }
    if (c == '/') return read_end_tag(t);
    return read_tag(t);
  }
}

RejectReason XmlScanner::read_end_tag(XmlToken& t) noexcept {
  p_ += 2;  // "</"
  if (p_ == end_) return RejectReason::truncated;
  if (!read_name(t.name)) return RejectReason::malformed_xml;
  skip_space();
  if (p_ == end_) return RejectReason::truncated;
  if (*p_ != '>') return RejectReason::malformed_xml;
  ++p_;
  t.kind = TokenKind::end_tag;
  t.self_closing = false;
  t.attribute_count = 0;
  return RejectReason::accepted;
}

RejectReason XmlScanner::read_tag(XmlToken& t) noexcept {
  ++p_;  // '<'
  if (p_ == end_) return RejectReason::truncated;
  if (!read_name(t.name)) return RejectReason::malformed_xml;
  t.kind = TokenKind::start_tag;
  t.self_closing = false;
  t.attribute_count = 0;
  while (true) {
    const char* before_space = p_;
    skip_space();
    if (p_ == end_) return RejectReason::truncated;
    if (*p_ == '>') {
      ++p_;
      return RejectReason::accepted;
    }
    if (*p_ == '/') {
      ++p_;
      if (p_ == end_) return RejectReason::truncated;
      if (*p_ != '>') return RejectReason::malformed_xml;
      ++p_;
      t.self_closing = true;
      return RejectReason::accepted;
    }
    // An attribute must be separated from the name or the previous attribute by space.
    if (p_ == before_space) return RejectReason::malformed_xml;
    std::string_view name;
    if (!read_name(name)) return RejectReason::malformed_xml;
    skip_space();
    if (p_ == end_) return RejectReason::truncated;
    if (*p_ != '=') return RejectReason::malformed_xml;
    ++p_;
    skip_space();
    if (p_ == end_) return RejectReason::truncated;
    const char quote = *p_;
    if (quote != '"' && quote != '\'') return RejectReason::malformed_xml;
    ++p_;
    // Values are short (a number): a plain loop beats memchr's call overhead.
    const char* value_begin = p_;
    while (p_ != end_ && *p_ != quote) {
      if (*p_ == '<') return RejectReason::malformed_xml;
      ++p_;
    }
    if (p_ == end_) return RejectReason::truncated;
    const auto value_size = static_cast<std::uint32_t>(p_ - value_begin);
    ++p_;
    if (t.attribute_count < kMaxAttributes)
      t.attributes[t.attribute_count++] = {name.data(), value_begin, static_cast<std::uint32_t>(name.size()),
                                           value_size};
  }
}

}  // namespace mint::rsi::detail
