#include <mint/core/dashboard_access.hpp>

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

namespace mint::core {

namespace {

bool is_ip_literal(const std::string& h) {
  unsigned char buf[16];
  return ::inet_pton(AF_INET, h.c_str(), buf) == 1 || ::inet_pton(AF_INET6, h.c_str(), buf) == 1;
}

bool same_secret(std::string_view a, std::string_view b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

}  // namespace

std::string host_of_header(std::string_view header) {
  std::string_view h = header;
  if (!h.empty() && h.front() == '[') {
    const auto close = h.find(']');
    h = close == std::string_view::npos ? std::string_view{} : h.substr(1, close - 1);
  } else if (const auto colon = h.find(':'); colon != std::string_view::npos && colon == h.rfind(':')) {
    h = h.substr(0, colon);
  }
  std::string out(h);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

std::string read_token_file(const std::string& file, std::string& why) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string token = text.str();
  while (!token.empty() && (token.back() == '\n' || token.back() == '\r' || token.back() == ' ')) token.pop_back();
  const bool url_safe = token.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-._~") ==
                        std::string::npos;
  if (!in) why = file + " cannot be read";
  else if (token.size() < 16) why = file + " holds fewer than 16 characters";
  else if (!url_safe) why = file + " holds characters a URL changes (use letters, digits, - . _ ~)";
  return why.empty() ? token : "";
}

bool is_loopback_host(std::string_view host) {
  const std::string h(host);
  in_addr v4{};
  if (::inet_pton(AF_INET, h.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  return h == "::1" || h == "localhost";
}

bool host_allowed(const DashboardAccess& access, std::string_view host_header) {
  const std::string host = host_of_header(host_header);
  if (host.empty()) return false;
  for (const auto& name : access.host_names)
    if (host_of_header(name) == host) return true;
  const std::string bound = host_of_header(access.bound_host);
  if (host == bound) return true;
  // Bound to every address: any address of this machine, written as a number (a rebinding page
  // carries its own name, never a number).
  if ((bound == "0.0.0.0" || bound == "::") && is_ip_literal(host)) return true;
  // Bound to loopback: its usual names.
  return is_loopback_host(bound) && is_loopback_host(host);
}

bool token_matches(const DashboardAccess& access, std::string_view query_token, std::string_view cookie_header,
                   std::string_view authorization_header) {
  if (access.token.empty()) return true;
  if (!query_token.empty() && same_secret(query_token, access.token)) return true;
  constexpr std::string_view kBearer = "Bearer ";
  if (authorization_header.starts_with(kBearer) &&
      same_secret(authorization_header.substr(kBearer.size()), access.token))
    return true;
  // "a=b; mint_live_token=T; c=d"
  const std::string key = std::string(kTokenCookie) + "=";
  for (std::size_t at = cookie_header.find(key); at != std::string_view::npos; at = cookie_header.find(key, at + 1)) {
    if (at != 0 && cookie_header[at - 1] != ' ' && cookie_header[at - 1] != ';') continue;
    std::string_view value = cookie_header.substr(at + key.size());
    value = value.substr(0, value.find(';'));
    if (same_secret(value, access.token)) return true;
  }
  return false;
}

}  // namespace mint::core
