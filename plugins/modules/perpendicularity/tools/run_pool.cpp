#include "run_pool.hpp"

#include <mint/experiment/progress.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace mint::perp_tools {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted.store(true); }

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: waitpid() returns EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

pid_t start_job(const Job& j) {
  fs::create_directories(j.dir);
  const std::string log_file = (j.dir / "log.txt").string();
  const pid_t pid = fork();
  if (pid == 0) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    std::vector<std::string> args = j.argv;
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    if (FILE* f = std::freopen(log_file.c_str(), "w", stdout)) (void)f;
    dup2(fileno(stdout), fileno(stderr));
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}
}  // namespace

std::vector<std::string> experiment_argv(const std::string& program, const std::string& config, const fs::path& dir,
                                         const std::vector<std::string>& sets, const std::string& duration,
                                         bool metrics_only, bool keep_csv,
                                         const std::vector<std::string>& plugin_dirs) {
  std::vector<std::string> argv{program, config, "--out", dir.string(), "--quiet", "--no-progress"};
  if (metrics_only) argv.push_back("--metrics-only");
  if (metrics_only && keep_csv) argv.push_back("--keep-csv");
  for (const auto& s : sets) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  if (!duration.empty()) {
    argv.push_back("--duration");
    argv.push_back(duration);
  }
  for (const auto& d : plugin_dirs) {
    argv.push_back("--plugin-path");
    argv.push_back(fs::absolute(d).lexically_normal().string());
  }
  return argv;
}

std::string run_error(const fs::path& dir) {
  std::ifstream in(dir / "log.txt");
  std::string line, out;
  constexpr std::string_view head = "mint: error: ";
  while (std::getline(in, line)) {
    if (line.rfind(head, 0) != 0) continue;
    out += (out.empty() ? "" : "; ") + line.substr(head.size());
  }
  return out;
}

std::string shell_quote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-+=./:,@") ==
                        std::string::npos)
    return s;
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool finished(const Job& j) {
  return fs::exists(j.dir / "metrics.json") && fs::exists(j.dir / "command.txt") &&
         read_text(j.dir / "command.txt") == j.identity;
}

std::string sibling_program(const std::string& name) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path p = self.parent_path() / name;
  if (ec || !fs::exists(p)) throw std::runtime_error("cannot find " + name + " beside " + self.string());
  return p.string();
}

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{}:{:02}", t / 60, t % 60);
}

bool interrupted() { return g_interrupted.load(); }

PoolResult run_pool(const std::vector<Job>& all, const PoolOptions& options) {
  PoolResult res;
  std::vector<const Job*> todo;
  for (const auto& j : all)
    if (!finished(j)) todo.push_back(&j);
  const std::size_t skipped = all.size() - todo.size();
  if (skipped > 0 && options.report_skipped)
    fmt::print("{} of {} runs already finished in this --out: not run again\n", skipped, all.size());
  install_interrupt_handler();
  const char* stop_env = std::getenv("MINT_COMPARE_STOP_AFTER");
  const std::size_t stop_after = stop_env ? std::strtoull(stop_env, nullptr, 10) : 0;
  const bool bar_on = options.progress && experiment::is_terminal(stderr);
  experiment::ProgressBar bar(std::cerr, static_cast<double>(todo.size()), "runs", bar_on,
                              std::chrono::milliseconds(200));
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  std::vector<std::pair<pid_t, const Job*>> running;
  std::size_t next = 0, done = 0;
  auto detail = [&] {
    const double eta = done > 0 ? elapsed() / static_cast<double>(done) * static_cast<double>(todo.size() - done)
                                : std::numeric_limits<double>::quiet_NaN();
    return fmt::format("{} running, {} failed, elapsed {}, ETA {}", running.size(), res.failed, clock_text(elapsed()),
                       clock_text(eta));
  };
  bool stopping = g_interrupted.load();
  while ((next < todo.size() && !stopping) || !running.empty()) {
    if (g_interrupted.load() && !stopping) {
      stopping = true;
      for (const auto& r : running) kill(r.first, SIGINT);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < std::max(1, options.jobs)) {
      const pid_t pid = start_job(*todo[next]);
      if (pid < 0) throw std::runtime_error("fork failed");
      running.emplace_back(pid, todo[next++]);
    }
    bar.update(static_cast<double>(done), detail());
    int st = 0;
    const pid_t pid = waitpid(-1, &st, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = std::find_if(running.begin(), running.end(), [&](const auto& r) { return r.first == pid; });
    if (it == running.end()) continue;
    const Job& j = *it->second;
    running.erase(it);
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    if (stopping) continue;  // stopped by us: not counted, discarded
    ++done;
    ++res.ran;
    if (code != 0) {
      ++res.failed;
      res.failures.emplace_back(&j, code);
      if (bar_on) std::cerr << "\n";
      fmt::print(std::cerr, "mint: run {} seed {} failed (exit code {}), see {}\n", j.label, j.seed, code,
                 (j.dir / "log.txt").string());
    }
    bar.update(static_cast<double>(done), detail());
    if (done == stop_after) g_interrupted.store(true);
  }
  if (!stopping) bar.finish(detail());
  else if (bar_on) std::cerr << "\n";
  res.interrupted = stopping;
  res.wall_s = elapsed();
  return res;
}

}  // namespace mint::perp_tools
