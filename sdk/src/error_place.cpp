// Where an error line's place ends (params.hpp: override_place, place_length).
#include <mint/sdk/params.hpp>

namespace mint::sdk {

namespace {
constexpr std::string_view kSet = "--set ";
constexpr std::string_view kEscapedQuote = "'\\''";  // a quote inside a shell-quoted word

// "FILE:LINE:COL: " (ConfigError's place); its length, or 0 when the line does not start so.
std::size_t file_place_length(std::string_view line) noexcept {
  std::size_t i = line.find(':');
  if (i == std::string_view::npos || i == 0) return 0;
  for (int field = 0; field < 2; ++field) {
    const std::size_t start = ++i;
    while (i < line.size() && line[i] >= '0' && line[i] <= '9') ++i;
    if (i == start || i >= line.size() || line[i] != ':') return 0;
  }
  return i + 1 < line.size() && line[i + 1] == ' ' ? i + 2 : i + 1;
}
}  // namespace

std::string override_place(std::string_view path, std::string_view value) {
  std::string arg(path);
  arg += '=';
  arg += value;
  if (value.find(": ") == std::string_view::npos && value.find('\'') == std::string_view::npos)
    return std::string(kSet) + arg;
  std::string quoted = std::string(kSet) + "'";
  for (char c : arg) quoted += c == '\'' ? std::string(kEscapedQuote) : std::string(1, c);
  return quoted + "'";
}

std::size_t place_length(std::string_view line) noexcept {
  if (!line.starts_with(kSet)) return file_place_length(line);
  std::size_t i = kSet.size();
  if (i < line.size() && line[i] == '\'') {  // quoted: the place ends at the closing quote
    for (++i; i < line.size(); ++i) {
      if (line.substr(i).starts_with(kEscapedQuote)) {
        i += kEscapedQuote.size() - 1;
      } else if (line[i] == '\'') {
        return line.substr(i + 1).starts_with(": ") ? i + 3 : 0;
      }
    }
    return 0;
  }
  const std::size_t colon = line.find(": ");  // unquoted: the value holds no ": "
  return colon == std::string_view::npos ? 0 : colon + 2;
}

}  // namespace mint::sdk
