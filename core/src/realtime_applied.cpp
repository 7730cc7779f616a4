// What the cycle thread runs with once cycle.realtime was applied (realtime.hpp), read back from
// the kernel rather than assumed: the start of a run logs it and summary.json keeps it.
#include <mint/core/realtime.hpp>

#include <fmt/core.h>

#include <fstream>
#include <string>

#include <pthread.h>
#include <sched.h>

namespace mint::core {

namespace {
// VmLck of /proc/self/status in kB; -1 when it cannot be read.
long locked_kb() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmLck:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}
}  // namespace

AppliedRealtime applied_realtime() {
  AppliedRealtime a;
  int policy = 0;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) == 0) {
    a.policy = policy == SCHED_FIFO ? "SCHED_FIFO" : policy == SCHED_RR ? "SCHED_RR" : "SCHED_OTHER";
    a.priority = param.sched_priority;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  if (pthread_getaffinity_np(pthread_self(), sizeof set, &set) == 0) {
    a.cpus = CPU_COUNT(&set);
    if (a.cpus == 1)
      for (int c = 0; c < CPU_SETSIZE; ++c)
        if (CPU_ISSET(static_cast<std::size_t>(c), &set)) a.cpu = c;
  }
  a.locked_kb = locked_kb();
  return a;
}

std::string to_string(const AppliedRealtime& a) {
  std::string text =
      a.policy == "SCHED_OTHER" ? "SCHED_OTHER (normal scheduling)" : fmt::format("{} {}", a.policy, a.priority);
  text += a.cpu >= 0 ? fmt::format(", CPU {}", a.cpu) : fmt::format(", not pinned ({} CPUs)", a.cpus);
  text += a.locked_kb > 0 ? fmt::format(", memory locked ({} kB)", a.locked_kb) : std::string(", memory not locked");
  return text;
}

}  // namespace mint::core
