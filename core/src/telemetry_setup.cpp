#include "telemetry_setup.hpp"

#include <cstdio>
#include <stdexcept>

namespace mint::core {

std::optional<LiveConfig> live_config_of(const RunConfig& cfg, const RunOptions& opt) {
  if (opt.no_live) return std::nullopt;
  std::optional<LiveConfig> live = cfg.live;
  if (!opt.live.empty()) {
    if (!live) live = LiveConfig{};
    const auto hp = parse_host_port(opt.live, live->host);
    if (!hp)
      throw std::runtime_error("--live: expected [HOST:]PORT such as 8080 or 0.0.0.0:8080, got '" + opt.live + "'");
    live->host = hp->host;
    live->port = hp->port;
    live->dashboard = true;
  }
  if (live && !live->enabled()) return std::nullopt;
  return live;
}

std::unique_ptr<Telemetry> start_telemetry(const RunConfig& cfg, const RunOptions& opt,
                                           std::vector<std::string> columns, PluginLoader& loader,
                                           spdlog::logger& log) {
  const auto live = live_config_of(cfg, opt);
  if (!live) return nullptr;
  TelemetrySetup setup;
  setup.live = *live;
  setup.period_ns = cfg.cycle.period_ns;
  std::vector<std::string> warnings;
  setup.meta = dashboard_meta(cfg, loader, &warnings);
  for (const auto& w : warnings) log.warn("{}", w);
  columns.insert(columns.end(), {"core.total_rotation_deg", "core.total_translation_mm"});
  auto t = std::make_unique<Telemetry>(std::move(columns), std::move(setup));
  if (cfg.cycle.clock == sdk::ClockKind::offline)
    log.warn("live view of an offline run: ticks are not paced, so most samples are dropped; use --clock realtime");
  if (const DashboardServer* s = t->server()) {
    // On stderr whatever the log level: the one line a user needs to open the page.
    std::fprintf(stderr, "live view: http://%s:%d/\n", s->host() == "0.0.0.0" ? "127.0.0.1" : s->host().c_str(),
                 s->port());
    std::fflush(stderr);
  }
  if (live->plotjuggler_port > 0)
    log.info("live view: PlotJuggler stream to udp://{}:{}", live->plotjuggler_host, live->plotjuggler_port);
  return t;
}

}  // namespace mint::core
