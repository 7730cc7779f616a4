#include <mint/core/realtime.hpp>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

namespace mint::core {

namespace {

std::string error_text(int error) { return std::strerror(error); }

void pin_to_cpu(int cpu, std::vector<std::string>& warnings) {
  if (cpu == -1) return;
  const long online = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpu < 0 || cpu >= CPU_SETSIZE) {
    warnings.push_back("realtime.cpu " + std::to_string(cpu) + " is not a CPU number (use 0.." +
                       std::to_string(online > 0 ? online - 1 : 0) +
                       ", or -1 for no pinning); the cycle thread is not pinned");
    return;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<std::size_t>(cpu), &set);
  if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set); rc != 0) {
    warnings.push_back("could not pin the cycle thread to CPU " + std::to_string(cpu) + " (" + error_text(rc) +
                       "; this machine has " + std::to_string(online) +
                       " online CPUs, or the CPU is outside this process's cpuset); not pinned");
  }
}

void set_fifo_priority(int priority, std::vector<std::string>& warnings) {
  if (priority == 0) return;
  const int lo = sched_get_priority_min(SCHED_FIFO);
  const int hi = sched_get_priority_max(SCHED_FIFO);
  if (priority < lo || priority > hi) {
    warnings.push_back("realtime.priority " + std::to_string(priority) + " is outside SCHED_FIFO's " +
                       std::to_string(lo) + ".." + std::to_string(hi) +
                       " (or 0 for normal scheduling); the cycle runs with normal scheduling");
    return;
  }
  sched_param param{};
  param.sched_priority = priority;
  if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); rc != 0) {
    warnings.push_back("could not set SCHED_FIFO priority " + std::to_string(priority) + " (" + error_text(rc) +
                       "); the cycle runs with normal scheduling. Allow it with CAP_SYS_NICE or an "
                       "rtprio limit (/etc/security/limits.conf)");
  }
}

void lock_memory(std::vector<std::string>& warnings) {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int e = errno;
    warnings.push_back("could not lock memory (mlockall: " + error_text(e) +
                       "); page faults may delay cycles. Allow it with CAP_IPC_LOCK or a larger "
                       "memlock limit (ulimit -l)");
  }
}

}  // namespace

std::vector<std::string> apply_realtime(const RealtimeSettings& settings) noexcept {
  std::vector<std::string> warnings;
  try {
    pin_to_cpu(settings.cpu, warnings);
    set_fifo_priority(settings.priority, warnings);
    if (settings.lock_memory) lock_memory(warnings);
  } catch (...) {
    // Only allocation of a warning text can throw; what was applied stays applied.
  }
  return warnings;
}

std::vector<std::string> apply_normal_scheduling() noexcept {
  std::vector<std::string> warnings;
  try {
    sched_param param{};
    param.sched_priority = 0;
    if (const int rc = pthread_setschedparam(pthread_self(), SCHED_OTHER, &param); rc != 0)
      warnings.push_back("could not return a helper thread to normal scheduling (" + error_text(rc) + ")");
    // Every CPU the machine has: the kernel keeps those of this process's cpuset.
    cpu_set_t set;
    CPU_ZERO(&set);
    const long configured = sysconf(_SC_NPROCESSORS_CONF);
    for (long c = 0; c < std::min<long>(configured > 0 ? configured : 1, CPU_SETSIZE); ++c)
      CPU_SET(static_cast<std::size_t>(c), &set);
    if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set); rc != 0)
      warnings.push_back("could not let a helper thread run on every CPU (" + error_text(rc) + ")");
  } catch (...) {
  }
  return warnings;
}

}  // namespace mint::core
