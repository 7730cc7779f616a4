#pragma once
// The end of a run: RunResult completed from the cycle's counters and statistics, and
// summary.json written (every plugin's report() included).
#include "cycle.hpp"

namespace mint::core {

// Fills in the figures the cycle kept (module faults, arbitration, stage timings, scheduler
// and recorder counts) and writes result.summary.
// `plugins`: the created plugins with their versions (PluginHost::created()).
void write_summary(const CycleParts& parts, const Cycle& cycle, const Recorder& recorder, RunResult& result,
                   const std::vector<std::string>& plugins);

// DIR/config.yaml: the configuration as the run used it (the file with its --set overrides
// applied), headed by comments naming the file, the seed and the plugins' versions.
inline constexpr const char* kEffectiveConfigFile = "config.yaml";
void write_effective_config(const RunConfig& cfg, const std::vector<std::string>& plugins,
                            const std::filesystem::path& dir);

}  // namespace mint::core
