#pragma once
// The end of a run: RunResult completed from the cycle's counters and statistics, and
// summary.json written (every plugin's report() included).
#include "cycle.hpp"

namespace mint::core {

// Fills in the figures the cycle kept (module faults, arbitration, stage timings, scheduler
// and recorder counts) and writes result.summary.
void write_summary(const CycleParts& parts, const Cycle& cycle, const Recorder& recorder, RunResult& result);

}  // namespace mint::core
