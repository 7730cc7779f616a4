#pragma once
// The live view of a run, set up by Runtime::run (telemetry.hpp, docs/live.md).
#include <mint/core/loader.hpp>
#include <mint/core/runtime.hpp>
#include <mint/core/telemetry.hpp>

#include <spdlog/logger.h>

#include <memory>
#include <string>
#include <vector>

namespace mint::core {

// The values the cycle hands to telemetry after run.csv's row (Cycle::record): the accumulated
// correction against the limits' totals.
inline constexpr std::size_t kTelemetryExtraColumns = 2;

// The configuration's `live:` with `--live` (RunOptions::live) applied; nullopt: no live view.
std::optional<LiveConfig> live_config_of(const RunConfig& cfg, const RunOptions& opt);

// Starts the live view (null when there is none); `columns` are run.csv's. Throws
// std::runtime_error when its address cannot be used. Logs the dashboard's address.
std::unique_ptr<Telemetry> start_telemetry(const RunConfig& cfg, const RunOptions& opt,
                                           std::vector<std::string> columns, PluginLoader& loader, spdlog::logger& log);

}  // namespace mint::core
