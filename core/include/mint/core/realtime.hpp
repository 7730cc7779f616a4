#pragma once
// Real-time settings for the calling thread (the cycle thread): SCHED_FIFO priority, pinning to
// one CPU, locking the process's memory. Each is optional; what cannot be applied (no
// privilege, no such CPU) is returned as a warning and the run goes on without it.
#include <string>
#include <vector>

namespace mint::core {

struct RealtimeSettings {
  int priority = 0;          // SCHED_FIFO priority 1..99; 0 = leave the scheduling policy alone
  int cpu = -1;              // pin the calling thread to this CPU; -1 = leave the affinity alone
  bool lock_memory = false;  // mlockall(MCL_CURRENT | MCL_FUTURE): no page faults in the cycle
};

// Applies the settings to the calling thread (memory locking applies to the whole process).
// Returns one sentence per setting that could not be applied, saying why and what to do; never
// throws, never aborts.
std::vector<std::string> apply_realtime(const RealtimeSettings& settings) noexcept;

// The opposite, for a helper thread (the live view's): normal scheduling (SCHED_OTHER, nice
// unchanged) and every CPU this process may use, whatever the thread that created it had (a new
// thread inherits its creator's policy and affinity, so one started from a SCHED_FIFO thread
// pinned to the cycle's CPU would compete with the cycle). Returns what could not be done.
std::vector<std::string> apply_normal_scheduling() noexcept;

}  // namespace mint::core
