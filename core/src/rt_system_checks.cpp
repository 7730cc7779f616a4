// `mint rt-check`'s judgement of the system facts (rt_check.hpp): one check a line, each with
// what to change.
#include <mint/core/rt_check.hpp>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <cstdlib>
#include <sstream>

namespace mint::core {

namespace {

using Checks = std::vector<SystemCheck>;

void add(Checks& out, std::string name, CheckStatus s, std::string value, std::string advice = {}) {
  out.push_back({std::move(name), s, std::move(value), std::move(advice)});
}

bool contains(const std::string& s, const char* part) { return s.find(part) != std::string::npos; }

// The soft limit of a /proc/self/limits line ("Max locked memory   65536   65536   bytes").
std::string soft_limit(const std::string& limits, const std::string& name) {
  std::stringstream in(limits);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(name, 0) == 0) {
      std::stringstream rest(line.substr(name.size()));
      std::string soft;
      rest >> soft;
      return soft;
    }
  return {};
}

bool has_capability(const std::string& cap_eff_hex, int bit) {
  if (cap_eff_hex.empty()) return false;
  const unsigned long long caps = std::strtoull(cap_eff_hex.c_str(), nullptr, 16);
  return (caps >> bit) & 1ULL;
}
constexpr int kCapIpcLock = 14;
constexpr int kCapSysNice = 23;

std::string cpu_name(int cpu) { return "CPU " + std::to_string(cpu); }

void check_kernel(const SystemFacts& f, Checks& out) {
  const std::string value = f.kernel_release + " (" + f.kernel_version + ")";
  if (f.sys_realtime == "1" || contains(f.kernel_version, "PREEMPT_RT"))
    add(out, "kernel", CheckStatus::ok, "PREEMPT_RT: " + value);
  else
    add(out, "kernel", CheckStatus::warn, "not PREEMPT_RT: " + value,
        "install and boot the real-time kernel (Debian 12: apt install linux-image-rt-amd64); a standard kernel "
        "can delay a wake-up by milliseconds under load");
}

void check_isolation(const SystemFacts& f, const RtCheckSettings& s, Checks& out) {
  if (s.cpu < 0) {
    add(out, "isolcpus", CheckStatus::warn, "the cycle thread is not pinned (isolated: '" + f.isolated + "')",
        "pin it to an isolated CPU: cycle.realtime.cpu in the configuration (or --cpu N here)");
    return;
  }
  const std::string n = std::to_string(s.cpu);
  if (parse_cpu_list(f.isolated).count(s.cpu))
    add(out, "isolcpus", CheckStatus::ok, cpu_name(s.cpu) + " is isolated (isolated: " + f.isolated + ")");
  else
    add(out, "isolcpus", CheckStatus::warn, cpu_name(s.cpu) + " is not isolated (isolated: '" + f.isolated + "')",
        "add isolcpus=" + n +
            " to GRUB_CMDLINE_LINUX in /etc/default/grub, update-grub, reboot: then only "
            "threads pinned there run on it");
  if (parse_cpu_list(f.nohz_full).count(s.cpu))
    add(out, "nohz_full", CheckStatus::ok, cpu_name(s.cpu) + " runs without the periodic tick");
  else
    add(out, "nohz_full", CheckStatus::warn,
        cpu_name(s.cpu) + " keeps the periodic tick (nohz_full: '" + f.nohz_full + "')",
        "add nohz_full=" + n + " rcu_nocbs=" + n + " to the kernel command line, beside isolcpus");
}

void check_cpu(const SystemFacts& f, const RtCheckSettings& s, Checks& out) {
  if (f.governor.empty())
    add(out, "cpufreq", CheckStatus::info, "no cpufreq driver (a virtual machine, or the frequency is set by the BIOS)",
        "on bare metal: set the BIOS power profile to maximum performance, C-states off");
  else if (f.governor == "performance") add(out, "cpufreq", CheckStatus::ok, "governor performance");
  else
    add(out, "cpufreq", CheckStatus::warn, "governor " + f.governor + ": the frequency drops while the cycle sleeps",
        "cpupower frequency-set -g performance (Debian: linux-cpupower), or the BIOS's performance profile");
  const auto siblings = parse_cpu_list(f.siblings);
  if (f.smt_active == "0" || (s.cpu >= 0 && siblings.size() == 1))
    add(out, "SMT", CheckStatus::ok, f.smt_active == "0" ? "off" : cpu_name(s.cpu) + " has its core to itself");
  else if (f.smt_active.empty()) add(out, "SMT", CheckStatus::info, "unknown (no /sys/devices/system/cpu/smt)");
  else
    add(out, "SMT", CheckStatus::warn,
        s.cpu >= 0 ? fmt::format("on: {} shares its core with CPUs {}", cpu_name(s.cpu), f.siblings) : "on",
        "switch SMT off (BIOS, or nosmt on the kernel command line), or isolate every sibling of the cycle's CPU");
  if (f.hypervisor)
    add(out, "machine", CheckStatus::warn,
        "a virtual machine: wake-ups wait whenever the host has not scheduled the vCPU",
        "measure and run on the cell PC itself (bare metal), or give the guest a dedicated, pinned core");
  else add(out, "machine", CheckStatus::ok, "no hypervisor flag in /proc/cpuinfo");
}

void check_throttling(const SystemFacts& f, Checks& out) {
  if (f.rt_runtime_us.empty()) {
    add(out, "rt throttling", CheckStatus::info, "unknown (no /proc/sys/kernel/sched_rt_runtime_us)");
    return;
  }
  const long runtime = std::atol(f.rt_runtime_us.c_str());
  const long period = f.rt_period_us.empty() ? 1'000'000 : std::atol(f.rt_period_us.c_str());
  if (runtime < 0) add(out, "rt throttling", CheckStatus::ok, "off (sched_rt_runtime_us = -1)");
  else if (runtime * 100 >= period * 95)
    add(out, "rt throttling", CheckStatus::ok,
        fmt::format("{} of {} us: a runaway real-time thread leaves the rest 5 %; the cycle sleeps most of its "
                    "period, so it is not throttled",
                    runtime, period));
  else
    add(out, "rt throttling", CheckStatus::warn,
        fmt::format("real-time threads get only {} of every {} us", runtime, period),
        "sysctl kernel.sched_rt_runtime_us=950000 (or -1), in /etc/sysctl.d/");
}

void check_limits(const SystemFacts& f, const RtCheckSettings& s, Checks& out) {
  const std::string memlock = soft_limit(f.limits, "Max locked memory");
  const std::string rtprio = soft_limit(f.limits, "Max realtime priority");
  if (!s.lock_memory)
    add(out, "memlock", CheckStatus::warn, "memory is not locked (cycle.realtime.lock_memory: false)",
        "set cycle.realtime.lock_memory: true, so that no page fault delays a cycle");
  else if (memlock == "unlimited" || has_capability(f.cap_eff, kCapIpcLock))
    add(out, "memlock", CheckStatus::ok, memlock == "unlimited" ? "limit unlimited" : "CAP_IPC_LOCK");
  else
    add(out, "memlock", CheckStatus::warn, "limit " + memlock + " bytes: mlockall of the whole process may fail",
        "LimitMEMLOCK=infinity in the service (mint@.service has it), or a memlock line in "
        "/etc/security/limits.d/ for an interactive user");
  if (s.priority == 0)
    add(out, "rtprio", CheckStatus::warn, "no real-time priority asked (cycle.realtime.priority: 0)",
        "set cycle.realtime.priority (80 leaves room above for the kernel's threads), or --priority here");
  else if (has_capability(f.cap_eff, kCapSysNice) || std::atoi(rtprio.c_str()) >= s.priority || rtprio == "unlimited")
    add(out, "rtprio", CheckStatus::ok,
        fmt::format("SCHED_FIFO {} allowed ({})", s.priority,
                    has_capability(f.cap_eff, kCapSysNice) ? "CAP_SYS_NICE" : "rtprio limit " + rtprio));
  else
    add(out, "rtprio", CheckStatus::bad,
        fmt::format("rtprio limit {} < priority {}: SCHED_FIFO is refused", rtprio, s.priority),
        "LimitRTPRIO=99 in the service (mint@.service has it), or an rtprio line in /etc/security/limits.d/ for an "
        "interactive user");
}

void check_rt_threads(const SystemFacts& f, const RtCheckSettings& s, Checks& out) {
  std::vector<std::string> rivals;
  std::size_t kernel_threads = 0;
  for (const auto& t : f.rt_threads) {
    const bool may_share = s.cpu < 0 || t.cpus.empty() || t.cpus.count(s.cpu);
    if (!may_share) continue;
    if (t.kernel) {
      ++kernel_threads;
      continue;
    }
    rivals.push_back(fmt::format("{} (pid {}, {} {})", t.comm, t.pid, t.policy == 1 ? "FIFO" : "RR", t.priority));
  }
  const std::string where = s.cpu < 0 ? "any CPU" : cpu_name(s.cpu);
  if (rivals.empty())
    add(out, "rt threads", CheckStatus::ok,
        fmt::format("no other process's real-time thread may run on {} ({} kernel threads)", where, kernel_threads));
  else
    add(out, "rt threads", CheckStatus::warn,
        fmt::format("{} real-time threads of other processes may run on {}: {}", rivals.size(), where,
                    fmt::join(rivals, ", ")),
        "move them off the cycle's CPU (taskset, or CPUAffinity= in their services) or give mint a higher priority");
}

}  // namespace

std::vector<SystemCheck> check_system(const SystemFacts& facts, const RtCheckSettings& settings) {
  Checks out;
  check_kernel(facts, out);
  check_isolation(facts, settings, out);
  check_cpu(facts, settings, out);
  check_throttling(facts, out);
  check_limits(facts, settings, out);
  check_rt_threads(facts, settings, out);
  return out;
}

}  // namespace mint::core
