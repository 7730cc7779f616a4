// `mint compare`: runs `mint experiment` for several variants (configurations, or one with
// --sweep) as processes of their own and compares their metrics.
#include "perp_commands.hpp"

#include <mint/experiment/commands.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <iostream>

namespace mint::perp_tools {

namespace {

struct CompareArgs {
  std::vector<std::string> configs;
  std::vector<std::string> sets;
  std::string sweep;  // key=v1,v2,...
  std::string out = "runs/compare";
  std::string duration;
  int jobs = 2;
};

struct Variant {
  std::string name;
  std::string config;
  std::vector<std::string> sets;
};

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

std::string safe_name(std::string s) {
  for (auto& c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
  return s;
}

// The variants: one a configuration, or one a value of --sweep key=v1,v2,... Names are unique
// (a repeated one gets _<index>). Empty, with the message printed, when the arguments are wrong.
std::vector<Variant> variants_of(const CompareArgs& a) {
  std::vector<Variant> variants;
  if (!a.sweep.empty()) {
    const auto eq = a.sweep.find('=');
    if (a.configs.size() != 1 || eq == std::string::npos) {
      fmt::print(std::cerr, "mint: error: --sweep key=v1,v2,... takes exactly one configuration\n");
      return {};
    }
    const std::string key = a.sweep.substr(0, eq);
    std::string values = a.sweep.substr(eq + 1);
    std::size_t i = 0;
    while (i <= values.size()) {
      const auto comma = values.find(',', i);
      const std::string v = values.substr(i, comma == std::string::npos ? std::string::npos : comma - i);
      if (!v.empty()) {
        Variant var{safe_name(v), a.configs[0], a.sets};
        var.sets.push_back(key + "=" + v);
        variants.push_back(var);
      }
      if (comma == std::string::npos) break;
      i = comma + 1;
    }
  } else {
    for (const auto& c : a.configs) variants.push_back({safe_name(stem(c)), c, a.sets});
  }
  if (variants.size() < 2) {
    fmt::print(std::cerr, "mint: error: compare needs at least two variants (configs, or --sweep with two values)\n");
    return {};
  }
  for (std::size_t i = 0; i < variants.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (variants[i].name == variants[j].name) variants[i].name += "_" + std::to_string(i);
  return variants;
}

// Starts `mint-experiment` for one variant, its stdout and stderr into OUT/<name>.log.
pid_t start_variant(const std::string& program, const Variant& v, const CompareArgs& a) {
  std::vector<std::string> args{program,   v.config,       "--out", (std::filesystem::path(a.out) / v.name).string(),
                                "--quiet", "--no-progress"};
  for (const auto& s : v.sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  if (!a.duration.empty()) {
    args.push_back("--duration");
    args.push_back(a.duration);
  }
  const std::string log_file = (std::filesystem::path(a.out) / (v.name + ".log")).string();
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    if (FILE* f = std::freopen(log_file.c_str(), "w", stdout)) (void)f;
    dup2(fileno(stdout), fileno(stderr));
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Runs every variant, `jobs` at a time; returns each one's exit status (128: killed), or an empty
// vector when a process could not be started.
std::vector<int> run_variants(const std::string& program, const std::vector<Variant>& variants, const CompareArgs& a) {
  std::vector<std::pair<pid_t, std::size_t>> running;
  std::vector<int> status(variants.size(), -1);
  std::size_t next = 0;
  while (next < variants.size() || !running.empty()) {
    while (next < variants.size() && static_cast<int>(running.size()) < std::max(1, a.jobs)) {
      const Variant& v = variants[next];
      const pid_t pid = start_variant(program, v, a);
      if (pid < 0) {
        fmt::print(std::cerr, "mint: error: fork failed\n");
        return {};
      }
      fmt::print("started {} ({}{})\n", v.name, v.config, v.sets.empty() ? "" : ", --set " + v.sets.back());
      running.emplace_back(pid, next++);
    }
    int st = 0;
    const pid_t done = wait(&st);
    for (auto it = running.begin(); it != running.end(); ++it) {
      if (it->first == done) {
        status[it->second] = WIFEXITED(st) ? WEXITSTATUS(st) : 128;
        fmt::print("finished {}: {}\n", variants[it->second].name,
                   status[it->second] == 0 ? "ok" : "failed, see " + variants[it->second].name + ".log");
        running.erase(it);
        break;
      }
    }
  }
  return status;
}

int run_compare(const CompareArgs& a) {
  const std::vector<Variant> variants = variants_of(a);
  if (variants.empty()) return kExitConfigError;
  // One `mint experiment` process per variant, `jobs` at a time: a crash or a bad config in one
  // variant does not take the others down, and both cores are used. mint-experiment is this
  // package's sibling program (the same folder as this one).
  std::filesystem::create_directories(a.out);
  std::error_code ec;
  const std::filesystem::path self_path = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::string experiment_program = (self_path.parent_path() / "mint-experiment").string();
  if (ec || !std::filesystem::exists(experiment_program)) {
    fmt::print(std::cerr, "mint: error: cannot find mint-experiment beside {}\n", self_path.string());
    return kExitFailure;
  }
  const auto wall_start = std::chrono::steady_clock::now();
  const std::vector<int> status = run_variants(experiment_program, variants, a);
  if (status.empty()) return kExitFailure;
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  std::vector<std::pair<std::string, std::filesystem::path>> runs;
  for (std::size_t i = 0; i < variants.size(); ++i)
    if (status[i] == 0) runs.emplace_back(variants[i].name, std::filesystem::path(a.out) / variants[i].name);
  if (runs.size() < 2) {
    fmt::print(std::cerr, "mint: error: fewer than two variants finished; nothing to compare\n");
    return kExitFailure;
  }
  const int rc = experiment::write_comparison(runs, a.out);
  fmt::print("{} variants in {:.2f} s wall; wrote {}/comparison.md and comparison.csv\n", runs.size(), wall_s, a.out);
  const bool all_ok = runs.size() == variants.size();
  return rc == 0 && all_ok ? kExitOk : kExitFailure;
}

}  // namespace

void add_compare_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "run the experiment for several variants and compare their metrics");
  cmd->add_option("configs", a->configs, "configurations (one with --sweep)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--sweep", a->sweep, "vary one key: key.path=v1,v2,...");
  cmd->add_option("--set", a->sets, "override for every variant: key.path=value (repeatable)");
  cmd->add_option("--out", a->out, "output directory");
  cmd->add_option("--duration", a->duration, "stop each run early")->check(duration_validator());
  cmd->add_option("--jobs", a->jobs, "variants run at once (default 2)");
  cmd->callback([&action, a] { action = [a] { return run_compare(*a); }; });
}

}  // namespace mint::perp_tools
