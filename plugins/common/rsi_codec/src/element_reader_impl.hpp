#pragma once
// Template bodies of element_reader.hpp.
#include "numbers.hpp"

namespace mint::rsi::detail {

template <std::size_t N, class IndexOf>
RejectReason read_value_attributes(XmlScanner& scanner, const XmlToken& start, IndexOf index_of,
                                   std::array<double, N>& values, XmlToken& scratch) noexcept {
  static_assert(N < 32);
  std::uint32_t seen = 0;
  for (std::size_t a = 0; a < start.attribute_count; ++a) {
    const XmlAttribute& attr = start.attributes[a];
    const int i = index_of(attr.name());
    if (i < 0) continue;  // an attribute we do not use
    const std::uint32_t bit = 1u << i;
    if (seen & bit) return RejectReason::duplicate_attribute;
    seen |= bit;
    if (const auto r = parse_real(attr.value(), values[static_cast<std::size_t>(i)]); r != RejectReason::accepted)
      return r;
  }
  if (seen != (1u << N) - 1u) return RejectReason::missing_attribute;
  return finish_empty_element(scanner, start, scratch);
}

template <class OnChild>
RejectReason walk_packet(std::string_view bytes, std::string_view root_name, TypeName& type, bool type_required,
                         OnChild&& on_child) noexcept {
  if (bytes.size() > kMaxPacketBytes) return RejectReason::too_large;
  XmlScanner scanner(bytes);
  XmlToken token;    // the root, then each child's start tag
  XmlToken scratch;  // the tokens inside a child

  // Prolog: whitespace (comments and declarations are skipped by the scanner).
  while (true) {
    if (const auto r = scanner.next(token); r != RejectReason::accepted) return r;
    if (token.kind == TokenKind::end_of_input) return RejectReason::empty;
    if (token.kind == TokenKind::text) {
      if (!is_blank(token.text)) return RejectReason::malformed_xml;
      continue;
    }
    break;
  }
  if (token.kind != TokenKind::start_tag) return RejectReason::malformed_xml;
  if (token.name != root_name) return RejectReason::wrong_root;
  if (const auto r = read_type_attribute(token, type, type_required); r != RejectReason::accepted) return r;

  if (!token.self_closing) {
    while (true) {
      if (const auto r = scanner.next(token); r != RejectReason::accepted) return r;
      if (token.kind == TokenKind::end_of_input) return RejectReason::truncated;
      if (token.kind == TokenKind::text) {
        if (!is_blank(token.text)) return RejectReason::nested_garbage;
        continue;
      }
      if (token.kind == TokenKind::end_tag) {
        if (token.name != root_name) return RejectReason::mismatched_tag;
        break;
      }
      const RejectReason r = on_child(static_cast<const XmlToken&>(token), scanner, scratch);
      if (r == RejectReason::count_) {
        if (const auto s = skip_element(scanner, token, 2, scratch); s != RejectReason::accepted) return s;
      } else if (r != RejectReason::accepted) {
        return r;
      }
    }
  }

  // After the root: only whitespace (and trailing NULs some senders append).
  while (true) {
    if (const auto r = scanner.next(token); r != RejectReason::accepted) return RejectReason::trailing_data;
    if (token.kind == TokenKind::end_of_input) return RejectReason::accepted;
    if (token.kind != TokenKind::text) return RejectReason::trailing_data;
    for (char c : token.text)
      if (!is_xml_space(c) && c != '\0') return RejectReason::trailing_data;
  }
}

}  // namespace mint::rsi::detail
