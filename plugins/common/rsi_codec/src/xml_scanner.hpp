#pragma once
// A pull tokenizer for the small XML subset RSI speaks: start/end tags with quoted attributes,
// text, comments and processing instructions (skipped). No DTDs, no entity decoding, no
// allocation. Tokens point into the input.
#include <mint/rsi/reject_reason.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace mint::rsi::detail {

// Pointer and length without default member initialisers: a token's attribute array is not
// zeroed on every tag (it is written before it is read).
struct XmlAttribute {
  const char* name_data;
  const char* value_data;
  std::uint32_t name_size;
  std::uint32_t value_size;
  std::string_view name() const noexcept { return {name_data, name_size}; }
  std::string_view value() const noexcept { return {value_data, value_size}; }  // raw, between the quotes
};

// Attributes kept per tag; further ones are syntax-checked but not stored.
inline constexpr std::size_t kMaxAttributes = 24;

enum class TokenKind { start_tag, end_tag, text, end_of_input };

struct XmlToken {
  TokenKind kind = TokenKind::end_of_input;
  std::string_view name;  // tag name (start_tag, end_tag)
  std::string_view text;  // character data (text)
  bool self_closing = false;
  std::size_t attribute_count = 0;
  std::array<XmlAttribute, kMaxAttributes> attributes;  // the first attribute_count are valid
};

constexpr bool is_xml_space(char c) noexcept { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

constexpr bool is_blank(std::string_view s) noexcept {
  for (char c : s)
    if (!is_xml_space(c)) return false;
  return true;
}

constexpr std::string_view trim(std::string_view s) noexcept {
  while (!s.empty() && is_xml_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_xml_space(s.back())) s.remove_suffix(1);
  return s;
}

class XmlScanner {
 public:
  explicit XmlScanner(std::string_view input) noexcept : p_(input.data()), end_(input.data() + input.size()) {}
  // Scans [begin, end): a parser that reads the common case itself hands the rest over here.
  XmlScanner(const char* begin, const char* end) noexcept : p_(begin), end_(end) {}

  // Reads the next token into `t`. Returns accepted, or why the bytes are not XML.
  RejectReason next(XmlToken& t) noexcept;

  bool at_end() const noexcept { return p_ == end_; }
  const char* position() const noexcept { return p_; }

 private:
  RejectReason read_tag(XmlToken& t) noexcept;
  RejectReason read_end_tag(XmlToken& t) noexcept;
  RejectReason skip_until(std::string_view terminator) noexcept;
  bool read_name(std::string_view& name) noexcept;
  void skip_space() noexcept {
    while (p_ != end_ && is_xml_space(*p_)) ++p_;
  }

  const char* p_;
  const char* end_;
};

}  // namespace mint::rsi::detail
