// The `live:` block of a configuration (docs/live.md, docs/configuration.md "live").
#include <mint/core/config.hpp>
#include <mint/core/dashboard_access.hpp>

#include <charconv>

namespace mint::core {

std::optional<HostPort> parse_host_port(std::string_view text, std::string_view default_host) {
  HostPort hp;
  hp.host = std::string(default_host);
  std::string_view port = text;
  if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    hp.host = std::string(text.substr(0, colon));
    port = text.substr(colon + 1);
    if (hp.host.empty()) return std::nullopt;
    for (char c : hp.host)
      if (c == ' ' || c == '/' || c == '[' || c == ']') return std::nullopt;
  }
  if (port.empty()) return std::nullopt;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), hp.port);
  if (ec != std::errc() || end != port.data() + port.size() || hp.port < 0 || hp.port > 65535) return std::nullopt;
  return hp;
}

LiveConfig read_live_config(const sdk::Params& live) {
  LiveConfig c;
  if (live.is_null()) return c;
  if (!live.is_map()) live.fail("", "expected a map: { port: 8080 } or { plotjuggler: 127.0.0.1:9870 }");
  live.reject_unknown_keys({"host", "port", "rate_hz", "max_clients", "plotjuggler", "host_names", "token_file"});
  c.host = live.string_or("host", c.host);
  if (c.host.empty()) live.fail("host", "the host is empty (127.0.0.1 for this PC only, 0.0.0.0 for every network)");
  if (live.has("port")) {
    const auto port = live.integer("port");
    if (port < 0 || port > 65535)
      live.fail("port", "expected a TCP port in [0, 65535] (0: any free port), got " + std::to_string(port));
    c.port = static_cast<int>(port);
    c.dashboard = true;
  }
  if (live.has("rate_hz")) c.rate_hz = live.number_in("rate_hz", 0.5, 200.0);
  if (live.has("max_clients")) {
    const auto n = live.integer("max_clients");
    if (n < 1 || n > 64) live.fail("max_clients", "expected 1 to 64 dashboard clients, got " + std::to_string(n));
    c.max_clients = static_cast<int>(n);
  }
  if (live.has("host_names")) {
    for (const auto& name : live.list("host_names")) {
      const std::string n = name.as_string();
      if (n.empty() || n.find_first_of(" /:[]") != std::string::npos)
        name.fail("", "expected a host name such as cell1.example.org (no port), got '" + n + "'");
      c.host_names.push_back(n);
    }
  }
  if (live.has("token_file")) c.token_file = live.file_path("token_file");
  if (c.dashboard && !is_loopback_host(c.host) && c.token_file.empty())
    live.fail("host", c.host +
                          " is not a loopback address: the live view then asks for a token; give live.token_file "
                          "(a file readable by mint holding the token, docs/live.md \"Access\")");
  if (live.has("plotjuggler")) {
    const std::string text = live.string("plotjuggler");
    const auto hp = parse_host_port(text, "127.0.0.1");
    if (!hp) live.fail("plotjuggler", "expected [HOST:]PORT such as 127.0.0.1:9870, got '" + text + "'");
    if (hp->port == 0) live.fail("plotjuggler", "PlotJuggler's UDP port cannot be 0");
    c.plotjuggler_host = hp->host;
    c.plotjuggler_port = hp->port;
  }
  return c;
}

}  // namespace mint::core
