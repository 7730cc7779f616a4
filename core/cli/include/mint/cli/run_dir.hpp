#pragma once
// Where a run's files go. A fixed folder (`--out DIR`, or `record: { dir: }` in the
// configuration), or, for a service that runs for months, a new folder per run under a root
// (`--run-root DIR`, or `record: { root: }`): <root>/<UTC time, 20261218T103610Z>/, with
// <root>/latest pointing at it and only the newest `keep` run folders kept (docs/deployment.md).
#include <cstddef>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

namespace mint::cli {

struct RunDirChoice {
  std::string out;       // --out
  std::string run_root;  // --run-root
  std::size_t keep = 0;  // --keep (0: the configuration's, else keep every run)
};

struct RunDirConfig {  // the configuration's record: block (core::RunConfig)
  std::string dir, root;
  std::size_t keep = 0;
};

// The folder name of a run started at `t` (UTC): "20261218T103610Z".
std::string run_folder_name(std::time_t t);

// Whether `name` is a run folder's name (a timestamp, possibly with "-N" when two runs started
// in the same second): only such folders are ever rotated away.
bool is_run_folder_name(const std::string& name);

// The run folders under `root`, oldest first.
std::vector<std::filesystem::path> list_run_folders(const std::filesystem::path& root);

// Removes the oldest run folders under `root` until `keep` runs with a cycle are left (keep = 0:
// none removed); runs without a cycle (is_empty_run) are removed and never count, except the
// newest, which is kept (the run starting now has no cycle yet). Returns the folders removed.
// A run folder whose summary.json says 0 cycles, or, without a summary, whose run.csv holds no row.
bool is_empty_run(const std::filesystem::path& run);
std::vector<std::filesystem::path> rotate_run_folders(const std::filesystem::path& root, std::size_t keep);
// After a run under a run root: the rotation again, now that the run's own cycles are known
// (during a run there are keep + 1 folders at most).
std::vector<std::filesystem::path> rotate_after_run(const RunDirChoice& cli, const RunDirConfig& cfg);

// The output folder for a run: --out, else --run-root, else record.dir, else record.root, else
// runs/last. Under a root, creates <root>/<timestamp>/ (a new one), points <root>/latest at it and
// rotates. Throws std::runtime_error when --out and --run-root are both given, when --keep is
// given without a root, or when the folder cannot be created.
std::filesystem::path choose_run_dir(const RunDirChoice& cli, const RunDirConfig& cfg, std::time_t now);

}  // namespace mint::cli
