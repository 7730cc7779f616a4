// `mint tune`: searches parameters of a configuration (--param KEY=LO..HI) toward an objective on
// its metrics (--objective "rise_time_ms<=60, overshoot_pct<=1"), each candidate run over the same
// seeds as `mint experiment --metrics-only` processes (the pool `mint compare` uses), by
// Nelder–Mead with restarts (experiment/optimizer.hpp). Writes best.yaml, history.csv,
// convergence.{png,svg} and result.json. docs/experiment.md "Tuning a loop".
#include "perp_commands.hpp"
#include "perp_tools.hpp"
#include "run_pool.hpp"

#include <mint/experiment/comparison.hpp>
#include <mint/experiment/grid.hpp>
#include <mint/experiment/grid_comparison.hpp>
#include <mint/experiment/objective.hpp>
#include <mint/experiment/optimizer.hpp>
#include <mint/experiment/plots.hpp>
#include <mint/experiment/progress.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

extern char** environ;

namespace mint::perp_tools {

namespace {
namespace fs = std::filesystem;

struct TuneArgs {
  std::string config;
  std::vector<std::string> params;  // KEY=LO..HI
  std::vector<std::string> sets;
  std::string objective;
  std::size_t seeds = 2;
  std::uint64_t seed_base = 1;
  std::size_t budget = 200;
  std::uint64_t seed = 1;
  std::string out = "runs/tune";
  std::string duration;
  std::string fold = "worst";
  int jobs = 0;
  bool no_progress = false;
  std::vector<std::string> plugin_dirs;  // --plugin-path: the check and every run
};

struct Param {
  std::string key;
  double lo = 0, hi = 1;
  bool integer = false;  // LO and HI written as integers: the values are rounded
};

[[noreturn]] void param_error(const std::string& text, std::size_t pos, const std::string& why) {
  throw std::invalid_argument("--param \"" + text + "\": column " + std::to_string(pos + 1) + ": " + why);
}

bool integer_literal(const std::string& s) {
  return !s.empty() && s.find_first_not_of("+-0123456789") == std::string::npos;
}

// KEY=LO..HI, LO < HI, numbers.
Param parse_param(const std::string& text) {
  Param p;
  const auto eq = text.find('=');
  if (eq == std::string::npos) param_error(text, text.size(), "expected KEY=LO..HI (no '=')");
  p.key = text.substr(0, eq);
  if (p.key.empty()) param_error(text, 0, "empty key before '='");
  if (p.key == "cycle.seed") param_error(text, 0, "cycle.seed is set by --seeds and --seed-base, not searched");
  const std::string range = text.substr(eq + 1);
  const auto dots = range.find("..");
  if (dots == std::string::npos) param_error(text, eq + 1, "expected a range LO..HI after '=', got '" + range + "'");
  const std::string lo = range.substr(0, dots), hi = range.substr(dots + 2);
  auto number = [&](const std::string& s, std::size_t pos, const char* which) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v))
      param_error(text, pos, std::string(which) + " '" + s + "' is not a number");
    return v;
  };
  p.lo = number(lo, eq + 1, "LO");
  p.hi = number(hi, eq + 1 + dots + 2, "HI");
  if (!(p.lo < p.hi)) param_error(text, eq + 1, fmt::format("empty range: LO ({}) must be below HI ({})", lo, hi));
  p.integer = integer_literal(lo) && integer_literal(hi);
  return p;
}

// A parameter's value at box coordinate u, as the text --set receives (5 significant digits).
std::string value_text(const Param& p, double u) {
  const double v = p.lo + u * (p.hi - p.lo);
  if (p.integer) return fmt::format("{}", std::llround(v));
  return fmt::format("{:.5g}", v);
}

// The number at a --set path in the configuration (nullopt when absent or not a number).
std::optional<double> value_at(const YAML::Node& root, const std::string& path) {
  YAML::Node node = YAML::Clone(root);
  std::string part;
  std::stringstream in(path);
  while (std::getline(in, part, '.')) {
    std::string name = part;
    std::vector<std::size_t> indices;
    const auto br = part.find('[');
    if (br != std::string::npos) {
      name = part.substr(0, br);
      for (std::size_t i = br; i < part.size() && part[i] == '[';) {
        const auto close = part.find(']', i);
        if (close == std::string::npos) return std::nullopt;
        try {
          indices.push_back(std::stoul(part.substr(i + 1, close - i - 1)));
        } catch (const std::exception&) {
          return std::nullopt;
        }
        i = close + 1;
      }
    }
    if (!name.empty()) {
      if (!node.IsMap() || !node[name]) return std::nullopt;
      node = node[name];
    }
    for (const auto i : indices) {
      if (!node.IsSequence() || i >= node.size()) return std::nullopt;
      node = node[i];
    }
  }
  if (!node.IsScalar()) return std::nullopt;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

// Scalars naming a file relative to the configuration's directory become absolute, so the file
// written into --out runs from there.
void absolutise_files(YAML::Node node, const fs::path& base) {
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->second.IsScalar()) {
        const std::string s = it->second.Scalar();
        std::error_code ec;
        if (!s.empty() && fs::path(s).is_relative() && s.find_first_of("/.") != std::string::npos &&
            fs::is_regular_file(base / s, ec))
          it->second = fs::absolute(base / s).lexically_normal().string();
      } else {
        absolutise_files(it->second, base);
      }
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) absolutise_files(node[i], base);
  }
}

// `mint check CONFIG --set ... --dry-run-cycles 0`, its output in `log`; returns its exit status.
int run_check(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  const std::string log_name = log.string();
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_name.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::vector<std::string> args = argv;
  std::vector<char*> cargv;
  for (auto& s : args) cargv.push_back(s.data());
  cargv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, cargv[0], &actions, nullptr, cargv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// One evaluated candidate.
struct Evaluation {
  std::size_t number = 0;           // 1-based, in the order evaluated
  std::vector<std::string> values;  // one per --param, as set
  std::vector<experiment::FlatMetrics> runs;
  std::size_t failed = 0;  // seeds whose run left no metrics
  experiment::ObjectiveResult result;
};

class Tuner {
 public:
  Tuner(const TuneArgs& a, std::vector<Param> params, experiment::Objective objective)
      : a_(a), params_(std::move(params)), objective_(std::move(objective)) {
    out_ = fs::absolute(a_.out).lexically_normal();
    config_ = fs::absolute(a_.config).lexically_normal().string();
    seeds_ = experiment::replicate_seeds(a_.seed_base, a_.seeds);
    program_ = sibling_program("mint-experiment");
    jobs_ = a_.jobs > 0 ? a_.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    fold_ = a_.fold == "mean" ? experiment::SeedFold::mean : experiment::SeedFold::worst;
  }

  int run() {
    if (const int rc = check_ranges(); rc != kExitOk) return rc;
    fs::create_directories(out_);
    open_history();
    const auto start = std::chrono::steady_clock::now();
    bar_ = std::make_unique<experiment::ProgressBar>(std::cerr, static_cast<double>(a_.budget), "evaluations",
                                                     !a_.no_progress && experiment::is_terminal(stderr),
                                                     std::chrono::milliseconds(200));
    experiment::NelderMeadOptions o;
    o.budget = a_.budget;
    o.seed = a_.seed;
    o.start = start_point();
    const auto nm = experiment::nelder_mead(
        params_.size(), [this](const std::vector<experiment::Point>& points) { return evaluate(points); }, o);
    wall_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (bar_->enabled()) bar_->finish(progress_detail());
    bar_.reset();
    restarts_ = nm.restarts;
    return finish(!broken_ && (nm.stopped || interrupted()));
  }

 private:
  // Every --param at its low and at its high end, through `mint check`: a wrong key or a value a
  // plugin refuses fails here, once, with the plugin's own message.
  int check_ranges() {
    fs::create_directories(out_);
    // `mint` names itself in $MINT when it runs a command of a package; else the one on PATH.
    const char* env = std::getenv("MINT");
    const std::string mint = env && *env ? env : "mint";
    for (const bool high : {false, true}) {
      std::vector<std::string> argv{mint, "check", config_, "--dry-run-cycles", "0"};
      for (const auto& s : a_.sets) argv.insert(argv.end(), {"--set", s});
      for (const auto& d : a_.plugin_dirs) argv.insert(argv.end(), {"--plugin-path", d});
      for (const auto& p : params_) argv.insert(argv.end(), {"--set", p.key + "=" + value_text(p, high ? 1.0 : 0.0)});
      const fs::path log = out_ / (high ? "check_high.log" : "check_low.log");
      const int rc = run_check(argv, log);
      if (rc != 0) {
        std::string first;
        std::ifstream in(log);
        for (std::string line; std::getline(in, line);)
          if (line.rfind("mint: error", 0) == 0 || line.rfind("error", 0) == 0 ||
              line.find(": error") != std::string::npos)
            fmt::print(std::cerr, "{}\n", line);
        fmt::print(std::cerr,
                   "mint: error: tune: the configuration with every --param at its {} end fails `mint check` "
                   "(exit code {}); see {}\n",
                   high ? "high" : "low", rc, log.string());
        return kExitConfigError;
      }
    }
    return kExitOk;
  }

  // The configuration's own values, where they lie inside the ranges; the centre elsewhere.
  experiment::Point start_point() const {
    experiment::Point u(params_.size(), 0.5);
    try {
      std::vector<core::Override> overrides;
      for (const auto& s : a_.sets) overrides.push_back(core::parse_override(s));
      const YAML::Node root = YAML::Load(core::load_config(config_, overrides).root.to_yaml());
      for (std::size_t i = 0; i < params_.size(); ++i)
        if (const auto v = value_at(root, params_[i].key); v && *v >= params_[i].lo && *v <= params_[i].hi)
          u[i] = (*v - params_[i].lo) / (params_[i].hi - params_[i].lo);
    } catch (const std::exception&) {
    }
    return u;
  }

  std::vector<std::string> sets_of(const std::vector<std::string>& values) const {
    std::vector<std::string> sets = a_.sets;
    for (std::size_t i = 0; i < params_.size(); ++i) sets.push_back(params_[i].key + "=" + values[i]);
    return sets;
  }

  // The batch objective: new candidates (by their values as set) get a number and run over the
  // seeds, all at once in one pool; a candidate seen before is not run again.
  std::vector<double> evaluate(const std::vector<experiment::Point>& points) {
    std::vector<std::size_t> index(points.size());
    std::vector<std::size_t> fresh;
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<std::string> values;
      for (std::size_t d = 0; d < params_.size(); ++d) values.push_back(value_text(params_[d], points[i][d]));
      const auto it = by_values_.find(values);
      if (it != by_values_.end()) {
        index[i] = it->second;
        continue;
      }
      Evaluation e;
      e.number = evaluations_.size() + 1;
      e.values = values;
      by_values_[values] = evaluations_.size();
      index[i] = evaluations_.size();
      fresh.push_back(evaluations_.size());
      evaluations_.push_back(std::move(e));
    }
    std::vector<Job> jobs;
    for (const auto k : fresh) {
      for (const auto seed : seeds_) {
        Job j;
        j.variant = k;
        j.label = fmt::format("evaluation {}", evaluations_[k].number);
        j.seed = seed;
        j.dir = out_ / "evals" / fmt::format("{:04}", evaluations_[k].number) / ("seed-" + std::to_string(seed));
        std::vector<std::string> sets = sets_of(evaluations_[k].values);
        sets.push_back("cycle.seed=" + std::to_string(seed));
        j.argv = experiment_argv(program_, config_, j.dir, sets, a_.duration, true, false, a_.plugin_dirs);
        j.identity = run_identity(config_, sets, a_.duration);
        jobs.push_back(std::move(j));
      }
    }
    for (const auto& j : jobs) reused_ += finished(j) ? 1 : 0;
    const PoolResult pool = run_pool(jobs, {jobs_, false, false});
    runs_ += pool.ran;
    if (!jobs.empty() && pool.ran > 0 && pool.failed == pool.ran && !pool.interrupted) {
      // Every run of the batch failed: the program or the configuration is broken, not the
      // candidate; searching on would only fill the history with failures.
      fmt::print(std::cerr, "mint: error: tune: every run of this step failed (see {}); stopping\n",
                 (jobs.front().dir / "log.txt").string());
      broken_ = true;
      for (const auto k : fresh) by_values_.erase(evaluations_[k].values);
      evaluations_.resize(fresh.empty() ? evaluations_.size() : fresh.front());
      return {};
    }
    std::vector<double> out;
    bool stop = false;
    for (std::size_t i = 0; i < points.size() && !stop; ++i) {
      Evaluation& e = evaluations_[index[i]];
      if (!e.result.constraints.empty()) {  // done before (or earlier in this batch)
        out.push_back(e.result.value);
        continue;
      }
      for (const auto& j : jobs) {
        if (j.variant != index[i]) continue;
        if (finished(j)) {
          e.runs.push_back(
              experiment::flatten_metrics_json(read_text(j.dir / "metrics.json"), (j.dir / "metrics.json").string()));
        } else {
          ++e.failed;
        }
      }
      if (pool.interrupted && e.failed > 0) {  // cut by Ctrl-C: not an evaluation
        stop = true;
        break;
      }
      e.result = experiment::evaluate_objective(objective_, e.runs, fold_);
      if (e.failed > 0) e.result.feasible = false;
      record(e);
      out.push_back(e.result.value);
    }
    if (stop || interrupted()) {
      // Forget the candidates that were cut, so the history and the numbers stay consistent.
      while (!evaluations_.empty() && evaluations_.back().result.constraints.empty()) {
        by_values_.erase(evaluations_.back().values);
        evaluations_.pop_back();
      }
      if (out.size() == points.size()) out.pop_back();  // tell the search to stop
    }
    return out;
  }

  void open_history() {
    history_.open(out_ / "history.csv", std::ios::trunc);
    history_ << "evaluation";
    for (const auto& p : params_) history_ << "," << p.key;
    for (const auto& c : objective_.constraints) history_ << "," << c.metric << "," << c.metric << ".key";
    history_ << ",objective,feasible,violated,failed_seeds";
    for (const auto& k : experiment::compared_metric_keys()) history_ << ",mean." << k;
    history_ << "\n";
  }

  static std::string number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : std::string(); }

  std::string violated(const Evaluation& e) const {
    std::string s;
    for (std::size_t i = 0; i < objective_.constraints.size(); ++i)
      if (!e.result.constraints[i].satisfied) s += (s.empty() ? "" : "; ") + objective_.constraints[i].text;
    if (e.failed > 0) s += (s.empty() ? "" : "; ") + fmt::format("{} run(s) failed", e.failed);
    return s;
  }

  void record(const Evaluation& e) {
    history_ << e.number;
    for (const auto& v : e.values) history_ << "," << v;
    for (const auto& c : e.result.constraints) history_ << "," << number(c.value) << "," << c.key;
    history_ << "," << number(e.result.value) << "," << (e.result.feasible ? 1 : 0) << ",\"" << violated(e) << "\","
             << e.failed;
    for (const auto& k : experiment::compared_metric_keys()) {
      double sum = 0;
      std::size_t n = 0;
      for (const auto& run : e.runs)
        for (const auto& [key, v] : run)
          if (key == k && std::isfinite(v)) sum += v, ++n;
      history_ << "," << (n > 0 ? number(sum / static_cast<double>(n)) : std::string());
    }
    history_ << "\n";
    history_.flush();
    const bool improved = best_ == kNone || experiment::better(e.result, evaluations_[best_].result);
    if (improved) {
      best_ = e.number - 1;
      write_best();
      if (bar_ && bar_->enabled()) std::cerr << "\r\033[K";
      fmt::print("evaluation {:>4}: {} {} objective {:.4g}{}\n", e.number, params_line(e),
                 e.result.feasible ? "meets the objective," : "does not meet it,", e.result.value,
                 e.result.feasible ? std::string() : " (" + violated(e) + ")");
      std::cout.flush();
    }
    if (bar_) bar_->update(static_cast<double>(evaluations_.size()), progress_detail());
  }

  std::string progress_detail() const {
    return fmt::format("{} runs, best {}", runs_,
                       best_ == kNone ? std::string("-")
                                      : fmt::format("{:.4g}{}", evaluations_[best_].result.value,
                                                    evaluations_[best_].result.feasible ? " (met)" : ""));
  }

  std::string params_line(const Evaluation& e) const {
    std::string s;
    for (std::size_t i = 0; i < params_.size(); ++i)
      s += (s.empty() ? "" : " ") + short_name(params_[i].key) + "=" + e.values[i];
    return s;
  }
  static std::string short_name(const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? key : key.substr(dot + 1);
  }

  // best.yaml: the configuration with the best values (and --set) applied, file names made
  // absolute, a header saying where it came from.
  void write_best() {
    const Evaluation& e = evaluations_[best_];
    std::vector<core::Override> overrides;
    for (const auto& s : sets_of(e.values)) overrides.push_back(core::parse_override(s));
    YAML::Node root = YAML::Load(core::load_config(config_, overrides).root.to_yaml());
    absolutise_files(root, fs::path(config_).parent_path());
    YAML::Emitter em;
    em << root;
    std::ofstream f(out_ / "best.yaml.tmp");
    f << "# Written by mint tune: " << config_ << " with the best values of " << out_.string()
      << "/history.csv (evaluation " << e.number << ").\n# objective: " << objective_.text << " ("
      << (e.result.feasible ? "met" : "NOT met")
      << fmt::format(", {} over seeds {}..{})\n", a_.fold, seeds_.front(), seeds_.back());
    for (std::size_t i = 0; i < params_.size(); ++i) f << "# " << params_[i].key << " = " << e.values[i] << "\n";
    for (std::size_t i = 0; i < objective_.constraints.size(); ++i)
      f << "#   " << objective_.constraints[i].text << ": " << number(e.result.constraints[i].value) << " ("
        << e.result.constraints[i].key << ")\n";
    f << em.c_str() << "\n";
    f.close();
    fs::rename(out_ / "best.yaml.tmp", out_ / "best.yaml");
  }

  int finish(bool was_interrupted) {
    history_.close();
    std::vector<experiment::ConvergencePoint> points;
    for (const auto& e : evaluations_) points.push_back({e.result.value, e.result.feasible});
    const auto plot = experiment::plot_convergence(points, "mint tune: " + fs::path(config_).filename().string(),
                                                   "convergence", out_, {});
    const std::size_t n = evaluations_.size();
    fmt::print("\n{} evaluations ({} runs{}; {} seed{} each, {} at a time) in {} wall ({:.1f} s), {} restart{}{}\n", n,
               runs_, reused_ > 0 ? fmt::format(", {} already finished in this --out", reused_) : std::string(),
               seeds_.size(), seeds_.size() == 1 ? "" : "s", jobs_, clock_text(wall_s_), wall_s_, restarts_,
               restarts_ == 1 ? "" : "s", was_interrupted ? ", interrupted" : "");
    nlohmann::json j;
    j["schema"] = "mint.tune/1";
    j["config"] = config_;
    j["objective"] = objective_.text;
    j["seeds"] = seeds_;
    j["fold"] = a_.fold;
    j["budget"] = a_.budget;
    j["search_seed"] = a_.seed;
    j["evaluations"] = n;
    j["runs"] = runs_;
    j["runs_reused"] = reused_;
    j["restarts"] = restarts_;
    j["wall_time_s"] = wall_s_;
    j["interrupted"] = was_interrupted;
    int rc = kExitOk;
    if (best_ == kNone) {
      fmt::print(std::cerr, "mint: tune: no evaluation finished\n");
      rc = was_interrupted ? 130 : kExitFailure;
    } else {
      const Evaluation& e = evaluations_[best_];
      j["best"]["evaluation"] = e.number;
      j["best"]["feasible"] = e.result.feasible;
      j["best"]["objective"] = e.result.value;
      for (std::size_t i = 0; i < params_.size(); ++i) j["best"]["params"][params_[i].key] = e.values[i];
      if (e.result.feasible) {
        fmt::print("best: evaluation {}, meets the objective \"{}\":\n", e.number, objective_.text);
      } else {
        // The closest: the constraint it misses most, and by how much.
        std::size_t worst = 0;
        for (std::size_t i = 1; i < e.result.constraints.size(); ++i)
          if (e.result.constraints[i].violation > e.result.constraints[worst].violation) worst = i;
        fmt::print(
            "the objective \"{}\" was NOT met in {} evaluations within these ranges.\n"
            "closest: evaluation {}; it misses {} most{}:\n",
            objective_.text, n, e.number, objective_.constraints[worst].text,
            std::isfinite(e.result.constraints[worst].value)
                ? fmt::format(" ({} = {})", e.result.constraints[worst].key, number(e.result.constraints[worst].value))
                : std::string(" (no value: no step rose on some seed)"));
        rc = kExitFailure;
      }
      for (std::size_t i = 0; i < params_.size(); ++i) fmt::print("  {} = {}\n", params_[i].key, e.values[i]);
      for (std::size_t i = 0; i < objective_.constraints.size(); ++i) {
        const auto& c = e.result.constraints[i];
        fmt::print("  {:<34} {:>10}  {:<26} {}\n", objective_.constraints[i].text,
                   std::isfinite(c.value) ? number(c.value) : std::string("no value"), c.key,
                   c.satisfied ? "ok" : "NOT met");
        j["best"]["constraints"].push_back({{"constraint", objective_.constraints[i].text},
                                            {"key", c.key},
                                            {"value", std::isfinite(c.value) ? nlohmann::json(c.value) : nullptr},
                                            {"satisfied", c.satisfied}});
      }
      std::string files = fmt::format("{}/best.yaml, {}/history.csv, {}/result.json", a_.out, a_.out, a_.out);
      for (const auto& f : plot.figures)
        for (const auto& file : f.files) files += ", " + (fs::path(a_.out) / file.filename()).string();
      fmt::print("wrote {}\n", files);
      fmt::print("run it: mint experiment {}/best.yaml --out runs/tuned\n", a_.out);
    }
    for (const auto& m : plot.messages) fmt::print(std::cerr, "mint: {}\n", m);
    std::ofstream(out_ / "result.json") << j.dump(2) << "\n";
    if (broken_) return kExitFailure;
    if (was_interrupted) {
      fmt::print(std::cerr,
                 "mint: interrupted after {} evaluations (kept); the same command resumes: finished runs are not run "
                 "again\n",
                 n);
      return 130;
    }
    return rc;
  }

  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const TuneArgs& a_;
  std::vector<Param> params_;
  experiment::Objective objective_;
  fs::path out_;
  std::string config_, program_;
  std::vector<std::uint64_t> seeds_;
  int jobs_ = 1;
  experiment::SeedFold fold_ = experiment::SeedFold::worst;
  std::vector<Evaluation> evaluations_;
  std::map<std::vector<std::string>, std::size_t> by_values_;
  std::size_t best_ = kNone, runs_ = 0, reused_ = 0, restarts_ = 0;
  bool broken_ = false;  // every run of a step failed
  double wall_s_ = 0;
  std::ofstream history_;
  std::unique_ptr<experiment::ProgressBar> bar_;
};

int run_tune(const TuneArgs& a) {
  std::vector<Param> params;
  experiment::Objective objective;
  try {
    if (a.params.empty()) throw std::invalid_argument("tune: give at least one --param KEY=LO..HI");
    for (const auto& p : a.params) {
      params.push_back(parse_param(p));
      for (std::size_t i = 0; i + 1 < params.size(); ++i)
        if (params[i].key == params.back().key)
          throw std::invalid_argument("--param \"" + p + "\": " + params.back().key + " is already searched");
    }
    if (a.objective.empty()) throw std::invalid_argument("tune: give --objective \"METRIC<=NUMBER, ...\"");
    objective = experiment::parse_objective(a.objective);
    if (a.seeds == 0) throw std::invalid_argument("--seeds: at least 1");
    if (a.budget == 0) throw std::invalid_argument("--budget: at least 1");
  } catch (const std::invalid_argument& e) {
    fmt::print(std::cerr, "mint: error: {}\n", e.what());
    return kExitConfigError;
  }
  Tuner tuner(a, std::move(params), std::move(objective));
  return tuner.run();
}

}  // namespace

void add_tune_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<TuneArgs>();
  auto* cmd = app.add_subcommand(
      "tune", "search parameters of a configuration toward an objective on its metrics (Nelder–Mead, over seeds)");
  cmd->add_option("config", a->config, "configuration file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--param", a->params,
                  "a parameter to search: key.path=LO..HI (as --set takes the key; integers when LO and HI are) "
                  "(repeatable)")
      ->type_name("KEY=LO..HI");
  cmd->add_option("--objective", a->objective,
                  "constraints on metrics.json: \"rise_time_ms<=60, overshoot_pct<=1\" (a name without rx/ry: both "
                  "axes); the first is minimised once all hold")
      ->type_name("TEXT");
  cmd->add_option("--set", a->sets, "override for every candidate: key.path=value (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--seeds", a->seeds, "run every candidate over N seeds: cycle.seed = BASE + r (default 2)");
  cmd->add_option("--seed-base", a->seed_base, "first seed of --seeds (default 1)");
  cmd->add_option("--over-seeds", a->fold, "fold the seeds: worst (default: every seed must meet it) or mean")
      ->check(CLI::IsMember({"worst", "mean"}));
  cmd->add_option("--budget", a->budget, "candidates evaluated at most (default 200)");
  cmd->add_option("--seed", a->seed, "the search's seed (its restarts); the same seed gives the same search");
  cmd->add_option("--out", a->out, "output directory (a rerun with the same one resumes)");
  cmd->add_option("--duration", a->duration, "stop each run early")->check(duration_validator());
  cmd->add_option("--jobs", a->jobs, "runs at once (default: the number of cores)");
  cmd->add_option("--plugin-path", a->plugin_dirs, "extra plugin directory, for every run (repeatable)")
      ->type_name("DIR");
  cmd->add_flag("--no-progress", a->no_progress, "no progress line");
  cmd->callback([&action, a] { action = [a] { return reporting_errors([&] { return run_tune(*a); }); }; });
}

}  // namespace mint::perp_tools
