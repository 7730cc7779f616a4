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

// What the calling thread runs with, read back from the kernel (realtime_applied.cpp).
struct AppliedRealtime {
  std::string policy = "SCHED_OTHER";  // SCHED_FIFO, SCHED_RR or SCHED_OTHER
  int priority = 0;
  int cpu = -1;         // the one CPU it is pinned to; -1: not pinned to one
  int cpus = 0;         // CPUs in its affinity mask
  long locked_kb = -1;  // VmLck of the process; 0: nothing locked, -1: unknown
};
AppliedRealtime applied_realtime();
// "SCHED_FIFO 80, CPU 3, memory locked (10240 kB)".
std::string to_string(const AppliedRealtime& a);

}  // namespace mint::core
