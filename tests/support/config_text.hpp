#pragma once
// Configurations as text for tests that edit a shipped file and expect a located error: the
// file's text, the message of the ConfigError a call throws, the line a piece of text is on.
#include <mint/sdk/params.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

namespace mint::test_support {

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The message of the ConfigError `fn` throws ("" when it throws none).
template <class F>
std::string config_error(F fn) {
  try {
    fn();
  } catch (const sdk::ConfigError& e) {
    return e.what();
  }
  return "";
}

// The 1-based line of the first `needle` in `text`, -1 when absent.
inline int line_of(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return -1;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

}  // namespace mint::test_support
