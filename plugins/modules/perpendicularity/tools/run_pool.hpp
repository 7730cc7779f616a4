#pragma once
// Runs of `mint experiment --metrics-only` as child processes, `jobs` at a time: what `mint compare`
// and `mint tune` share (a run's directory, its identity for resuming, the pool, Ctrl-C).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mint::perp_tools {

// One process to run: a variant (or a tuning candidate) on one seed.
struct Job {
  std::size_t variant = 0;  // the caller's index
  std::string label;        // named in a failure message ("variant X seed 3 failed")
  std::uint64_t seed = 0;
  std::filesystem::path dir;
  std::vector<std::string> argv;  // argv[0]: mint-experiment
  std::string identity;           // what command.txt holds once it has finished
};

// The argv of `mint-experiment CONFIG --out DIR --quiet --no-progress [--metrics-only]
// [--keep-csv] [--set S]... [--duration D] [--plugin-path DIR]...` (plugin directories absolute,
// so that the line runs from any directory).
std::vector<std::string> experiment_argv(const std::string& program, const std::string& config,
                                         const std::filesystem::path& dir, const std::vector<std::string>& sets,
                                         const std::string& duration, bool metrics_only, bool keep_csv,
                                         const std::vector<std::string>& plugin_dirs = {});

// The error a run that did not finish left in its log.txt (its "mint: error:" lines, joined),
// or empty.
std::string run_error(const std::filesystem::path& dir);

// A finished run: metrics.json, and command.txt equal to the job's identity.
bool finished(const Job& j);

// A program beside this one (mint-experiment, mint); throws std::runtime_error when absent.
std::string sibling_program(const std::string& name);

std::string shell_quote(const std::string& s);
std::string read_text(const std::filesystem::path& p);
std::string clock_text(double seconds);  // m:ss or h:mm:ss; "?" when not finite

struct PoolResult {
  std::size_t ran = 0, failed = 0;
  bool interrupted = false;
  double wall_s = 0;
  std::vector<std::pair<const Job*, int>> failures;  // each failed job with its exit code
};

struct PoolOptions {
  int jobs = 1;
  bool progress = true;        // a progress line with an ETA (on a terminal only)
  bool report_skipped = true;  // "N of M runs already finished in this --out"
};

// Runs the jobs not finished yet, `jobs` at a time; Ctrl-C (SIGINT, SIGTERM) stops the running
// ones (their runs are discarded) and starts no more. The handler stays installed, so a caller
// with several pools asks interrupted() between them. Tests: MINT_COMPARE_STOP_AFTER=N behaves
// as a Ctrl-C once N runs of a pool have finished.
PoolResult run_pool(const std::vector<Job>& all, const PoolOptions& options);
bool interrupted();

}  // namespace mint::perp_tools
