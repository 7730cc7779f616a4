// `mint compare`: the variants of a comparison (configurations × --sweep axes, each over the same
// seeds) run as `mint experiment --metrics-only` processes, `--jobs` at a time, then compared over
// the seeds (mean, standard deviation, 95 % CI, ranking with a paired test). Also: finished run
// directories compared (`mint compare DIR1 DIR2 ...`), a plan of self-contained command lines for
// another engine (`--plan jobs.txt`: GNU parallel, a Slurm array) and its results merged
// (`--collect DIR`). docs/experiment.md "Comparing runs".
#include "perp_commands.hpp"
#include "perp_tools.hpp"
#include "run_pool.hpp"

#include <mint/experiment/grid.hpp>
#include <mint/experiment/grid_comparison.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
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
  std::vector<std::string> labels;  // VALUE=NAME: a sweep value's name
  std::size_t seeds = 0;            // 0: each variant once, with its configuration's seed
  std::uint64_t seed_base = 1;
  std::string out = "runs/compare";
  std::string duration;
  int jobs = 0;  // 0: the number of cores
  bool keep_runs = false;
  bool run_plots = false;  // each run's own figures (implies keep_runs)
  std::vector<std::string> plot_metrics;
  std::string rank;
  std::string plan;                      // write the command lines here, run nothing
  std::string collect;                   // merge the finished runs of a plan's directory
  std::vector<std::string> plugin_dirs;  // --plugin-path, for the check and every run
  bool no_progress = false;
};

// The seed a variant's configuration runs with when --seeds is not given (validates it too).
std::uint64_t config_seed(const Variant& v) {
  std::vector<core::Override> overrides;
  for (const auto& s : v.sets) overrides.push_back(core::parse_override(s));
  return core::load_config(v.config, overrides).cycle.seed;
}

// Every variant loaded as its runs will load it (its --set values, the offline clock, every plugin
// created), before anything runs: one that does not load stops the comparison with its located
// error (docs/experiment.md "Runs"). Returns kExitOk or kExitConfigError.
int load_every_variant(const std::vector<Variant>& variants, const CompareArgs& a) {
  SessionTweaks offline;
  offline.clock = sdk::ClockKind::offline;
  std::vector<std::string> refused;
  // The plugins' info lines at creation, once a variant, would bury the errors: warnings only.
  auto& log = *core::default_logger();
  const auto level = log.level();
  log.set_level(spdlog::level::warn);
  for (const auto& v : variants) {
    const ConfigOptions o{v.config, v.sets, a.plugin_dirs};
    if (with_runtime(o, offline, [](core::Runtime&) { return kExitOk; }) != kExitOk) refused.push_back(v.name);
  }
  log.set_level(level);
  if (refused.empty()) return kExitOk;
  std::string names;
  for (const auto& n : refused) names += (names.empty() ? "" : ", ") + n;
  fmt::print(std::cerr, "mint: error: compare: {} of {} variants do not load ({}): nothing was run\n", refused.size(),
             variants.size(), names);
  return kExitConfigError;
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
      j.label = variants[i].name;
      j.argv = experiment_argv(program, config, j.dir, sets, a.duration, !a.run_plots, a.keep_runs, a.plugin_dirs);
      j.identity = run_identity(config, sets, a.duration);
      jobs.push_back(std::move(j));
    }
  }
  return jobs;
}

// plan.json: the variants, their coordinates and seeds, and each run's directory (relative to the
// plan's, so a copy of the directory is collected from itself) and command (absolute paths: the
// lines run anywhere).
void write_plan(const fs::path& out, const std::vector<Variant>& variants, const std::vector<Job>& jobs) {
  const fs::path base = fs::absolute(out).lexically_normal();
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
    r["dir"] = job.dir.lexically_relative(base).generic_string();
    r["identity"] = job.identity;
    r["argv"] = job.argv;
    j["runs"].push_back(r);
  }
  fs::create_directories(out);
  std::ofstream(out / "plan.json") << j.dump(2) << "\n";
}

experiment::FlatMetrics read_metrics(const fs::path& dir) {
  return experiment::flatten_metrics_json(read_text(dir / "metrics.json"), (dir / "metrics.json").string());
}

// Why a job did not finish: the errors its log holds, else the exit code the pool saw; empty when
// nothing says it ran (a plan's line not run yet).
std::string failure_of(const Job& j, const std::vector<std::pair<const Job*, int>>& failures) {
  std::string error = run_error(j.dir);
  for (const auto& [job, code] : failures)
    if (job == &j && error.empty())
      error = fmt::format("exit code {}, no error line; see {}", code, (j.dir / "log.txt").string());
  return error;
}

// The finished runs of the plan, as the comparison takes them; the runs that failed kept with
// their errors.
std::vector<experiment::VariantRuns> gather(const std::vector<Variant>& variants, const std::vector<Job>& jobs,
                                            std::size_t& missing,
                                            const std::vector<std::pair<const Job*, int>>& failures = {}) {
  std::vector<experiment::VariantRuns> out(variants.size());
  for (std::size_t i = 0; i < variants.size(); ++i) {
    out[i].name = variants[i].name;
    out[i].coordinates = variants[i].coordinates;
  }
  missing = 0;
  for (const auto& j : jobs) {
    if (!finished(j)) {
      ++missing;
      if (std::string error = failure_of(j, failures); !error.empty())
        out[j.variant].failed.push_back({j.seed, std::move(error)});
      continue;
    }
    out[j.variant].seeds.push_back(j.seed);
    out[j.variant].runs.push_back(read_metrics(j.dir));
  }
  std::erase_if(out, [](const auto& v) { return v.runs.empty() && v.failed.empty(); });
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
  if (std::none_of(runs.begin(), runs.end(), [](const auto& v) { return !v.runs.empty(); })) {
    fmt::print(std::cerr, "mint: error: no finished run to compare\n");
    for (const auto& v : runs)
      for (const auto& f : v.failed) fmt::print(std::cerr, "mint: error: {} seed {}: {}\n", v.name, f.seed, f.error);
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
    job.label = name;
    job.seed = r.at("seed");
    const fs::path run_dir = r.at("dir").get<std::string>();
    job.dir = run_dir.is_absolute() ? run_dir : (dir / run_dir).lexically_normal();  // absolute: an older plan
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
  try {
    experiment::apply_value_labels(axes, a.labels);
  } catch (const std::invalid_argument& e) {
    fmt::print(std::cerr, "mint: error: {}\n", e.what());
    return kExitConfigError;
  }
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
  // Every variant is loaded once here: a wrong --set or a missing key fails now, not in 64 logs.
  if (const int rc = load_every_variant(variants, a); rc != kExitOk) return rc;
  std::vector<std::vector<std::uint64_t>> seeds;
  for (const auto& v : variants)
    seeds.push_back(a.seeds > 0 ? experiment::replicate_seeds(a.seed_base, a.seeds)
                                : std::vector<std::uint64_t>{config_seed(v)});
  const std::vector<Job> jobs = jobs_of(variants, seeds, a, sibling_program("mint-experiment"), a.seeds > 0);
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
  const PoolResult pool = run_pool(jobs, {jobs_at_once, !a.no_progress, true});
  std::size_t missing = 0;
  const auto runs = gather(variants, jobs, missing, pool.failures);
  fmt::print("{} runs in {:.2f} s wall ({} at a time){}\n", pool.ran, pool.wall_s, jobs_at_once,
             pool.failed ? fmt::format(", {} failed", pool.failed) : std::string());
  const bool interrupted = pool.interrupted && missing > 0;  // a Ctrl-C after the last run ended is none
  if (interrupted)
    notes.push_back(fmt::format("Interrupted: {} of {} runs finished; the same command resumes.", jobs.size() - missing,
                                jobs.size()));
  const int rc = write_result(runs, a.out, a, notes);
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
  cmd->add_option("--label", a->labels,
                  "name a sweep value in the variant names, tables and figures: VALUE=NAME (repeatable)")
      ->type_name("VALUE=NAME");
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
  cmd->add_option("--plugin-path", a->plugin_dirs, "extra plugin directory, for every run (repeatable)")
      ->type_name("DIR");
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
