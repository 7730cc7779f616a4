#pragma once
// Who may read the live view (docs/live.md, "Access"): the Host header must name the address the
// server is bound to or a configured name (a page on another site cannot read the data through
// DNS rebinding: its requests carry that site's name), and with a token (live.token_file,
// required off loopback) a request must carry it: `?token=`, the cookie the first such request
// sets, or `Authorization: Bearer`.
#include <string>
#include <string_view>
#include <vector>

namespace mint::core {

struct DashboardAccess {
  std::string bound_host;               // the address the server listens on ("127.0.0.1", "0.0.0.0", "::1")
  std::vector<std::string> host_names;  // live.host_names: names the page may be opened under
  std::string token;                    // empty: no token asked (loopback)
};

// The host part of a Host header ("127.0.0.1:8080" -> "127.0.0.1", "[::1]:8080" -> "::1"), lower case.
std::string host_of_header(std::string_view header);
// Is a request with this Host header for us?
bool host_allowed(const DashboardAccess& access, std::string_view host_header);
// Does the request carry the token (no token configured: yes)? Compared in constant time.
bool token_matches(const DashboardAccess& access, std::string_view query_token, std::string_view cookie_header,
                   std::string_view authorization_header);
inline constexpr const char* kTokenCookie = "mint_live_token";
// The token in `file` (trailing blanks and newlines cut): at least 16 characters, letters, digits
// or -._~ (it travels in ?token= as it is). Else "" and `why` ("FILE cannot be read", ...).
std::string read_token_file(const std::string& file, std::string& why);
// Is `host` a loopback address (127.0.0.0/8, ::1) or "localhost"?
bool is_loopback_host(std::string_view host);

}  // namespace mint::core
