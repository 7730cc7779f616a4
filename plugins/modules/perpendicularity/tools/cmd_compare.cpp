// `mint compare`: the variants of a comparison (configurations × --sweep axes, each over the same
// seeds) run as `mint experiment --metrics-only` processes, `--jobs` at a time, then compared over
// the seeds (mean, standard deviation, 95 % CI, ranking with a paired test). Also: finished run
// directories compared (`mint compare DIR1 DIR2 ...`), a plan of self-contained command lines for
// another engine (`--plan jobs.txt`: GNU parallel, a Slurm array) and its results merged
// (`--collect DIR`). docs/experiment.md "Comparing runs".
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/experiment/grid.hpp>
#include <mint/experiment/grid_comparison.hpp>
#include <mint/experiment/progress.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace mint::perp_tools {

namespace {
namespace fs = std::filesystem;
using experiment::Variant;

struct CompareArgs {
  std::vector<std::string> inputs;  // configurations, or finished run directories
  std::vector<std::string> sets;
  std::vector<std::string> sweeps;  // key=v1,v2,... (YAML values)
  std::size_t seeds = 0;            // 0: each variant once, with its configuration's seed
  std::uint64_t seed_base = 1;
  std::string out = "runs/compare";
  std::string duration;
  int jobs = 0;  // 0: the number of cores
  bool keep_runs = false;
  bool run_plots = false;  // each run's own figures (implies keep_runs)
  std::vector<std::string> plot_metrics;
  std::string rank;
  std::string plan;     // write the command lines here, run nothing
  std::string collect;  // merge the finished runs of a plan's directory
  bool no_progress = false;
};

// One process to run: a variant on one seed.
struct Job {
  std::size_t variant = 0;
  std::uint64_t seed = 0;
  fs::path dir;
  std::vector<std::string> argv;  // argv[0]: mint-experiment
  std::string identity;           // what command.txt holds once it has finished
};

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

std::string experiment_program() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  const fs::path p = self.parent_path() / "mint-experiment";
  if (ec || !fs::exists(p)) throw std::runtime_error("cannot find mint-experiment beside " + self.string());
  return p.string();
}

// The seed a variant's configuration runs with when --seeds is not given (validates it too).
std::uint64_t config_seed(const Variant& v) {
  std::vector<core::Override> overrides;
  for (const auto& s : v.sets) overrides.push_back(core::parse_override(s));
  return core::load_config(v.config, overrides).cycle.seed;
}

std::vector<Job> jobs_of(const std::vector<Variant>& variants, const std::vector<std::vector<std::uint64_t>>& seeds,
                         const CompareArgs& a, const std::string& program, bool use_seed_sets) {
  std::vector<Job> jobs;
  const fs::path out = fs::absolute(a.out).lexically_normal();
  for (std::size_t i = 0; i < variants.size(); ++i) {
    for (const auto seed : seeds[i]) {
      Job j;
      j.variant = i;
      j.seed = seed;
      j.dir = out / variants[i].name / ("seed-" + std::to_string(seed));
      const std::string config = fs::absolute(variants[i].config).lexically_normal().string();
      std::vector<std::string> sets = variants[i].sets;
      if (use_seed_sets) sets.push_back("cycle.seed=" + std::to_string(seed));
      j.argv = {program, config, "--out", j.dir.string(), "--quiet", "--no-progress"};
      if (!a.run_plots) j.argv.push_back("--metrics-only");
      if (a.keep_runs && !a.run_plots) j.argv.push_back("--keep-csv");
      for (const auto& s : sets) {
        j.argv.push_back("--set");
        j.argv.push_back(s);
      }
      if (!a.duration.empty()) {
        j.argv.push_back("--duration");
        j.argv.push_back(a.duration);
      }
      j.identity = run_identity(config, sets, a.duration);
      jobs.push_back(std::move(j));
    }
  }
  return jobs;
}

// plan.json: the variants, their coordinates and seeds, and each run's directory and command.
void write_plan(const fs::path& out, const std::vector<Variant>& variants, const std::vector<Job>& jobs) {
  nlohmann::json j;
  j["schema"] = "mint.compare-plan/1";
  for (std::size_t i = 0; i < variants.size(); ++i) {
    nlohmann::json v;
    v["name"] = variants[i].name;
    v["config"] = variants[i].config;
    v["sets"] = variants[i].sets;
    for (const auto& [label, value] : variants[i].coordinates) v["coordinates"].push_back({label, value});
    j["variants"].push_back(v);
  }
  for (const auto& job : jobs) {
    nlohmann::json r;
    r["variant"] = variants[job.variant].name;
    r["seed"] = job.seed;
    r["dir"] = job.dir.string();
    r["identity"] = job.identity;
    r["argv"] = job.argv;
    j["runs"].push_back(r);
  }
  fs::create_directories(out);
  std::ofstream(out / "plan.json") << j.dump(2) << "\n";
}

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

std::string clock_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const auto t = static_cast<long>(s + 0.5);
  return t >= 3600 ? fmt::format("{}:{:02}:{:02}", t / 3600, t / 60 % 60, t % 60)
                   : fmt::format("{}:{:02}", t / 60, t % 60);
}

struct PoolResult {
  std::size_t ran = 0, failed = 0;
  bool interrupted = false;
  double wall_s = 0;
};

// Runs the jobs not finished yet, `jobs` at a time, with a progress line (terminal only) and an
// ETA; Ctrl-C (SIGINT, SIGTERM) stops the running ones (their runs are discarded) and starts no more.
PoolResult run_pool(const std::vector<Job>& all, const std::vector<Variant>& variants, int jobs, bool progress) {
  PoolResult res;
  std::vector<const Job*> todo;
  for (const auto& j : all)
    if (!finished(j)) todo.push_back(&j);
  const std::size_t skipped = all.size() - todo.size();
  if (skipped > 0) fmt::print("{} of {} runs already finished in this --out: not run again\n", skipped, all.size());
  install_interrupt_handler();
  // Tests: behave as if Ctrl-C came once this many runs have finished (an interrupted sweep).
  const char* stop_env = std::getenv("MINT_COMPARE_STOP_AFTER");
  const std::size_t stop_after = stop_env ? std::strtoull(stop_env, nullptr, 10) : 0;
  const bool bar_on = progress && experiment::is_terminal(stderr);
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
  bool stopping = false;
  while ((next < todo.size() && !stopping) || !running.empty()) {
    if (g_interrupted.load() && !stopping) {
      stopping = true;
      for (const auto& r : running) kill(r.first, SIGINT);
    }
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < std::max(1, jobs)) {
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
      if (bar_on) std::cerr << "\n";
      fmt::print(std::cerr, "mint: run {} seed {} failed (exit code {}), see {}\n", variants[j.variant].name, j.seed,
                 code, (j.dir / "log.txt").string());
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

experiment::FlatMetrics read_metrics(const fs::path& dir) {
  return experiment::flatten_metrics_json(read_text(dir / "metrics.json"), (dir / "metrics.json").string());
}

// The finished runs of the plan, as the comparison takes them.
std::vector<experiment::VariantRuns> gather(const std::vector<Variant>& variants, const std::vector<Job>& jobs,
                                            std::size_t& missing) {
  std::vector<experiment::VariantRuns> out(variants.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    out[i].name = variants[i].name;
    out[i].coordinates = variants[i].coordinates;
  }
  missing = 0;
  for (const auto& j : jobs) {
    if (!finished(j)) {
      ++missing;
      continue;
    }
    out[j.variant].seeds.push_back(j.seed);
    out[j.variant].runs.push_back(read_metrics(j.dir));
  }
  std::erase_if(out, [](const auto& v) { return v.runs.empty(); });
  return out;
}

experiment::GridComparisonOptions comparison_options(const CompareArgs& a, std::vector<std::string> notes) {
  experiment::GridComparisonOptions o;
  o.rank = a.rank;
  o.plot_metrics = a.plot_metrics;
  o.notes = std::move(notes);
  return o;
}

int write_result(const std::vector<experiment::VariantRuns>& runs, const fs::path& out, const CompareArgs& a,
                 std::vector<std::string> notes) {
  if (runs.empty()) {
    fmt::print(std::cerr, "mint: error: no finished run to compare\n");
    return kExitFailure;
  }
  return experiment::write_grid_comparison(runs, out, comparison_options(a, std::move(notes)), std::cout, std::cerr) ==
                 0
             ? kExitOk
             : kExitConfigError;
}

// Plan and variants back from a plan.json (--collect).
void read_plan(const fs::path& dir, std::vector<Variant>& variants, std::vector<Job>& jobs) {
  std::ifstream in(dir / "plan.json");
  if (!in) throw std::runtime_error((dir / "plan.json").string() + ": not found (written by mint compare --plan)");
  const auto j = nlohmann::json::parse(in);
  for (const auto& v : j.at("variants")) {
    Variant var{v.at("name"), v.at("config"), v.at("sets").get<std::vector<std::string>>(), {}};
    if (v.contains("coordinates"))
      for (const auto& c : v["coordinates"]) var.coordinates.emplace_back(c[0], c[1]);
    variants.push_back(var);
  }
  for (const auto& r : j.at("runs")) {
    Job job;
    const std::string name = r.at("variant");
    const auto it = std::find_if(variants.begin(), variants.end(), [&](const Variant& v) { return v.name == name; });
    if (it == variants.end()) throw std::runtime_error((dir / "plan.json").string() + ": unknown variant " + name);
    job.variant = static_cast<std::size_t>(it - variants.begin());
    job.seed = r.at("seed");
    job.dir = r.at("dir").get<std::string>();
    job.identity = r.at("identity");
    job.argv = r.at("argv").get<std::vector<std::string>>();
    jobs.push_back(std::move(job));
  }
}

int collect(const CompareArgs& a) {
  std::vector<Variant> variants;
  std::vector<Job> jobs;
  read_plan(a.collect, variants, jobs);
  std::size_t missing = 0;
  const auto runs = gather(variants, jobs, missing);
  if (missing > 0) fmt::print("{} of {} runs of the plan are not finished: left out\n", missing, jobs.size());
  const fs::path out = a.out == "runs/compare" ? fs::path(a.collect) : fs::path(a.out);
  return write_result(
      runs, out, a,
      {fmt::format("Collected from {}: {} of {} runs finished.", a.collect, jobs.size() - missing, jobs.size())});
}

// `mint compare DIR1 DIR2 ...`: each a run directory (metrics.json), a variant's directory
// (seed-*/metrics.json), or a comparison's --out (plan.json: its variants).
int compare_directories(const CompareArgs& a) {
  std::vector<experiment::VariantRuns> runs;
  for (const auto& d : a.inputs) {
    const fs::path dir(d);
    if (fs::exists(dir / "plan.json")) {
      std::vector<Variant> variants;
      std::vector<Job> jobs;
      read_plan(dir, variants, jobs);
      std::size_t missing = 0;
      for (auto& v : gather(variants, jobs, missing)) runs.push_back(std::move(v));
      continue;
    }
    experiment::VariantRuns v;
    v.name = experiment::file_safe(fs::absolute(dir).lexically_normal().filename().string());
    if (fs::exists(dir / "metrics.json")) {
      const auto summary = effective_config_of(dir);
      std::uint64_t seed = 0;
      try {
        seed = nlohmann::json::parse(read_text(dir / "summary.json")).value("seed", std::uint64_t{0});
      } catch (const std::exception&) {
      }
      (void)summary;
      v.seeds.push_back(seed);
      v.runs.push_back(read_metrics(dir));
    } else {
      for (const auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.rfind("seed-", 0) != 0 || !fs::exists(e.path() / "metrics.json")) continue;
        v.seeds.push_back(std::stoull(n.substr(5)));
        v.runs.push_back(read_metrics(e.path()));
      }
    }
    if (v.runs.empty())
      throw std::runtime_error(d +
                               ": no metrics.json (nor seed-*/metrics.json); for a run recorded by mint run: "
                               "mint experiment --analyse-only " +
                               d);
    for (const auto& other : runs)
      if (other.name == v.name) v.name += "_" + std::to_string(runs.size());
    runs.push_back(std::move(v));
  }
  if (runs.size() < 2) {
    fmt::print(std::cerr, "mint: error: compare needs at least two variants\n");
    return kExitConfigError;
  }
  std::string listed;
  for (const auto& d : a.inputs) listed += " " + d;
  return write_result(runs, a.out, a, {"Compared run directories:" + listed + "."});
}

int run_compare(const CompareArgs& a) {
  if (!a.collect.empty()) return collect(a);
  if (a.inputs.empty()) {
    fmt::print(std::cerr, "mint: error: compare: give configurations, run directories, or --collect DIR\n");
    return kExitConfigError;
  }
  const bool dirs = std::all_of(a.inputs.begin(), a.inputs.end(), [](const auto& p) { return fs::is_directory(p); });
  const bool files = std::none_of(a.inputs.begin(), a.inputs.end(), [](const auto& p) { return fs::is_directory(p); });
  if (!dirs && !files) {
    fmt::print(std::cerr, "mint: error: compare: give either configurations or run directories, not both\n");
    return kExitConfigError;
  }
  if (dirs) return compare_directories(a);

  std::vector<experiment::SweepAxis> axes;
  try {
    for (const auto& s : a.sweeps) axes.push_back(experiment::parse_sweep(s));
  } catch (const std::invalid_argument& e) {
    fmt::print(std::cerr, "mint: error: {}\n", e.what());
    return kExitConfigError;
  }
  experiment::set_sweep_labels(axes);
  for (const auto& ax : axes)
    if (a.seeds > 0 && ax.key == "cycle.seed") {
      fmt::print(std::cerr, "mint: error: --sweep cycle.seed=... and --seeds N both set the seed; use one\n");
      return kExitConfigError;
    }
  const std::vector<Variant> variants = experiment::expand_grid(a.inputs, axes, a.sets);
  if (variants.size() < 2 && a.seeds < 2) {
    fmt::print(std::cerr,
               "mint: error: compare needs at least two variants (configurations, --sweep values), or one "
               "over --seeds N >= 2\n");
    return kExitConfigError;
  }
  // Every variant's configuration is loaded once here: a wrong --set fails now, not in 64 logs.
  std::vector<std::vector<std::uint64_t>> seeds;
  for (const auto& v : variants)
    seeds.push_back(a.seeds > 0 ? experiment::replicate_seeds(a.seed_base, a.seeds)
                                : std::vector<std::uint64_t>{config_seed(v)});
  const std::vector<Job> jobs = jobs_of(variants, seeds, a, experiment_program(), a.seeds > 0);
  write_plan(a.out, variants, jobs);

  const std::string seed_note =
      a.seeds > 0
          ? fmt::format("Seeds {}..{} (cycle.seed = {} + r for replicate r = 0..{}), the same for every variant.",
                        a.seed_base, a.seed_base + a.seeds - 1, a.seed_base, a.seeds - 1)
          : std::string("One run a variant, with its configuration's cycle.seed.");
  std::vector<std::string> notes{
      fmt::format("{} variants × {} seeds = {} runs.", variants.size(), a.seeds > 0 ? a.seeds : 1, jobs.size()),
      seed_note};
  if (!a.plan.empty()) {
    std::ofstream plan(a.plan);
    for (const auto& j : jobs) {
      std::string line;
      for (const auto& arg : j.argv) line += (line.empty() ? "" : " ") + shell_quote(arg);
      plan << line << "\n";
    }
    if (!plan) throw std::runtime_error("cannot write " + a.plan);
    fmt::print(
        "wrote {} ({} command lines, one a run) and {}/plan.json; when they have run: mint compare --collect {}\n",
        a.plan, jobs.size(), a.out, a.out);
    return kExitOk;
  }
  const int jobs_at_once = a.jobs > 0 ? a.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const PoolResult pool = run_pool(jobs, variants, jobs_at_once, !a.no_progress);
  std::size_t missing = 0;
  const auto runs = gather(variants, jobs, missing);
  fmt::print("{} runs in {:.2f} s wall ({} at a time){}\n", pool.ran, pool.wall_s, jobs_at_once,
             pool.failed ? fmt::format(", {} failed", pool.failed) : std::string());
  const bool interrupted = pool.interrupted && missing > 0;  // a Ctrl-C after the last run ended is none
  if (interrupted)
    notes.push_back(fmt::format("Interrupted: {} of {} runs finished; the same command resumes.", jobs.size() - missing,
                                jobs.size()));
  const int rc = runs.empty() ? kExitFailure : write_result(runs, a.out, a, notes);
  if (interrupted) {
    fmt::print(std::cerr, "mint: interrupted: {} of {} runs finished (kept); run the same command again to finish\n",
               jobs.size() - missing, jobs.size());
    return 130;
  }
  return rc == kExitOk && missing == 0 ? kExitOk : (rc == kExitOk ? kExitFailure : rc);
}

}  // namespace

void add_compare_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<CompareArgs>();
  auto* cmd = app.add_subcommand("compare", "run the experiment for several variants over seeds and compare them");
  cmd->add_option("inputs", a->inputs,
                  "configurations (with --sweep: each swept), or finished run directories to compare")
      ->check(CLI::ExistingPath);
  cmd->add_option("--sweep", a->sweeps,
                  "vary a key: key.path=v1,v2,... (YAML values: k=[1,2],[3,4]); several make a grid (repeatable)")
      ->type_name("KEY=VALUES");
  cmd->add_option("--set", a->sets, "override for every variant: key.path=value (repeatable)")->type_name("KEY=VALUE");
  cmd->add_option("--seeds", a->seeds, "run every variant over N seeds: cycle.seed = BASE + r, r = 0..N-1");
  cmd->add_option("--seed-base", a->seed_base, "first seed of --seeds (default 1)");
  cmd->add_option("--out", a->out, "output directory (a rerun with the same one resumes)");
  cmd->add_option("--duration", a->duration, "stop each run early")->check(duration_validator());
  cmd->add_option("--jobs", a->jobs, "runs at once (default: the number of cores)");
  cmd->add_flag("--keep-runs", a->keep_runs, "keep each run's run.csv (default: metrics only)");
  cmd->add_flag("--run-plots", a->run_plots, "each run's own figures and report.md (implies --keep-runs)");
  cmd->add_option("--plot", a->plot_metrics, "an interval figure of this metric across variants (repeatable)")
      ->type_name("METRIC");
  cmd->add_option("--rank", a->rank, "rank the variants by this metric, with a paired t-test against the best")
      ->type_name("METRIC");
  cmd->add_option("--plan", a->plan, "write one self-contained command line a run to FILE; run nothing")
      ->type_name("FILE");
  cmd->add_option("--collect", a->collect, "compare the finished runs of a --plan's output directory")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--no-progress", a->no_progress, "no progress line");
  cmd->callback([&action, a] {
    action = [a] {
      return reporting_errors([&] {
        if (a->run_plots) a->keep_runs = true;
        return run_compare(*a);
      });
    };
  });
}

}  // namespace mint::perp_tools
