// `mint rt-check`'s system checks (rt_check.hpp): what the kernel, the CPU and the limits of this
// process allow a real-time cycle, read from /proc and /sys under a root folder.
#include <mint/core/rt_check.hpp>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <charconv>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mint::core {

const char* to_string(CheckStatus s) noexcept {
  switch (s) {
    case CheckStatus::ok: return "ok";
    case CheckStatus::warn: return "warn";
    case CheckStatus::bad: return "bad";
    case CheckStatus::info: return "info";
  }
  return "unknown";
}

std::set<int> parse_cpu_list(const std::string& text) {
  std::set<int> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, ',')) {
    int lo = 0, hi = 0;
    const char* b = part.data();
    const char* e = b + part.size();
    while (b < e && (*b == ' ' || *b == '\n')) ++b;
    auto [p, ec] = std::from_chars(b, e, lo);
    if (ec != std::errc()) continue;
    hi = lo;
    if (p < e && *p == '-' && std::from_chars(p + 1, e, hi).ec != std::errc()) continue;
    for (int c = lo; c <= hi && c - lo < 4096; ++c) out.insert(c);
  }
  return out;
}

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return {};
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
  return t;
}

// The value of "Key:\tvalue" in a /proc status file.
std::string status_field(const std::string& status, const std::string& key) {
  std::stringstream in(status);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key + ":", 0) == 0) {
      std::string v = line.substr(key.size() + 1);
      v.erase(0, v.find_first_not_of(" \t"));
      return v;
    }
  return {};
}

// One task's real-time policy from its stat line (fields after the comm's closing parenthesis:
// state is field 3; rt_priority is field 40, policy field 41).
bool read_rt_thread(const fs::path& task_dir, int pid, RtThread& t) {
  const std::string stat = read_text(task_dir / "stat");
  const auto close = stat.rfind(')');
  if (close == std::string::npos) return false;
  std::stringstream in(stat.substr(close + 2));
  std::vector<std::string> f;
  for (std::string w; in >> w;) f.push_back(w);
  if (f.size() < 39) return false;  // f[0] is field 3
  t.priority = std::atoi(f[37].c_str());
  t.policy = std::atoi(f[38].c_str());
  if (t.policy != 1 && t.policy != 2) return false;
  t.pid = pid;
  t.tid = std::atoi(task_dir.filename().c_str());
  t.comm = read_text(task_dir / "comm");
  const std::string status = read_text(task_dir / "status");
  t.cpus = parse_cpu_list(status_field(status, "Cpus_allowed_list"));
  t.kernel = status_field(status, "PPid") == "2" || pid == 2;
  return true;
}

std::vector<RtThread> read_rt_threads(const fs::path& proc) {
  std::vector<RtThread> out;
  std::error_code ec;
  const std::string self = fs::exists(proc / "self", ec) ? fs::read_symlink(proc / "self", ec).filename().string() : "";
  for (const auto& entry : fs::directory_iterator(proc, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos || name == self) continue;
    std::error_code ec2;
    for (const auto& task : fs::directory_iterator(entry.path() / "task", ec2)) {
      RtThread t;
      if (read_rt_thread(task.path(), std::atoi(name.c_str()), t)) out.push_back(std::move(t));
    }
  }
  return out;
}

}  // namespace

SystemFacts probe_system(const fs::path& root, int cpu) {
  SystemFacts f;
  const fs::path proc = root / "proc";
  const fs::path cpus = root / "sys/devices/system/cpu";
  const fs::path this_cpu = cpus / ("cpu" + std::to_string(cpu < 0 ? 0 : cpu));
  f.kernel_release = read_text(proc / "sys/kernel/osrelease");
  f.kernel_version = read_text(proc / "sys/kernel/version");
  f.sys_realtime = read_text(root / "sys/kernel/realtime");
  f.cmdline = read_text(proc / "cmdline");
  f.isolated = read_text(cpus / "isolated");
  f.nohz_full = read_text(cpus / "nohz_full");
  f.online = read_text(cpus / "online");
  f.governor = read_text(this_cpu / "cpufreq/scaling_governor");
  f.smt_active = read_text(cpus / "smt/active");
  f.siblings = read_text(this_cpu / "topology/thread_siblings_list");
  f.rt_runtime_us = read_text(proc / "sys/kernel/sched_rt_runtime_us");
  f.rt_period_us = read_text(proc / "sys/kernel/sched_rt_period_us");
  f.limits = read_text(proc / "self/limits");
  f.cap_eff = status_field(read_text(proc / "self/status"), "CapEff");
  const std::string cpuinfo = read_text(proc / "cpuinfo");
  f.hypervisor = cpuinfo.find(" hypervisor") != std::string::npos;
  f.rt_threads = read_rt_threads(proc);
  return f;
}

}  // namespace mint::core
