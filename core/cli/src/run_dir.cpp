#include <mint/cli/run_dir.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace mint::cli {

std::string run_folder_name(std::time_t t) {
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%dT%H%M%SZ", &utc);
  return text;
}

bool is_run_folder_name(const std::string& name) {
  static const std::regex pattern("^[0-9]{8}T[0-9]{6}Z(-[0-9]+)?$");
  return std::regex_match(name, pattern);
}

namespace {
// Chronological order: the timestamp, then the "-N" suffix as a number.
bool older(const fs::path& a, const fs::path& b) {
  const std::string x = a.filename().string(), y = b.filename().string();
  const std::string xs = x.substr(0, 16), ys = y.substr(0, 16);
  if (xs != ys) return xs < ys;
  auto suffix = [](const std::string& s) { return s.size() > 17 ? std::stoul(s.substr(17)) : 0ul; };
  return suffix(x) < suffix(y);
}

// A new folder <root>/<name>[-N] (never an existing one).
fs::path new_run_folder(const fs::path& root, const std::string& name) {
  fs::create_directories(root);
  for (int n = 1; n < 1000; ++n) {
    const fs::path p = root / (n == 1 ? name : name + "-" + std::to_string(n));
    std::error_code ec;
    if (fs::create_directory(p, ec)) return p;
    if (ec) throw std::runtime_error("cannot create the run folder " + p.string() + ": " + ec.message());
  }
  throw std::runtime_error("cannot create a run folder under " + root.string() + ": 999 runs in the same second");
}

void point_latest(const fs::path& root, const fs::path& run) {
  const fs::path latest = root / "latest";
  const fs::path tmp = root / ".latest.new";
  std::error_code ec;
  fs::remove(tmp, ec);
  fs::create_directory_symlink(run.filename(), tmp, ec);
  if (!ec) fs::rename(tmp, latest, ec);  // atomic: `latest` always names a run
}
}  // namespace

std::vector<fs::path> list_run_folders(const fs::path& root) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec))
    if (!e.is_symlink() && e.is_directory() && is_run_folder_name(e.path().filename().string()))
      out.push_back(e.path());
  std::sort(out.begin(), out.end(), older);
  return out;
}

bool is_empty_run(const fs::path& run) {
  std::ifstream summary(run / "summary.json");
  if (summary) {
    std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    static const std::regex no_cycles("\"cycles\":\\s*0\\s*[,}]");
    return std::regex_search(text, no_cycles);
  }
  std::ifstream csv(run / "run.csv");  // a run that ended without its summary (killed): its rows
  std::string line;
  int lines = 0;
  while (lines < 2 && std::getline(csv, line)) ++lines;
  return lines < 2;
}

std::vector<fs::path> rotate_run_folders(const fs::path& root, std::size_t keep) {
  std::vector<fs::path> removed;
  if (keep == 0) return removed;
  auto runs = list_run_folders(root);
  const auto remove = [&](const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (!ec) removed.push_back(p);
  };
  // Runs without a cycle (the controller never came, a start that failed) do not count toward
  // `keep`: they go, the newest (the run starting or just ended) excepted, which is kept.
  std::vector<fs::path> real;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const bool newest = i + 1 == runs.size();
    if (!is_empty_run(runs[i])) real.push_back(runs[i]);
    else if (!newest) remove(runs[i]);
  }
  for (std::size_t i = 0; i + keep < real.size(); ++i) remove(real[i]);
  return removed;
}

namespace {
std::string run_root_of(const RunDirChoice& cli, const RunDirConfig& cfg) {
  std::string root = cli.run_root;
  if (cli.out.empty() && root.empty() && cfg.dir.empty()) root = cfg.root;
  return root;
}
}  // namespace

std::vector<fs::path> rotate_after_run(const RunDirChoice& cli, const RunDirConfig& cfg) {
  const std::string root = run_root_of(cli, cfg);
  if (!cli.out.empty() || root.empty()) return {};
  return rotate_run_folders(root, cli.keep > 0 ? cli.keep : cfg.keep);
}

fs::path choose_run_dir(const RunDirChoice& cli, const RunDirConfig& cfg, std::time_t now) {
  if (!cli.out.empty() && !cli.run_root.empty())
    throw std::runtime_error("--out and --run-root exclude each other: one fixed folder, or a new folder per run");
  const std::string root = run_root_of(cli, cfg);
  if (cli.keep > 0 && root.empty())
    throw std::runtime_error("--keep rotates the run folders under a run root: give --run-root DIR or record.root");
  if (!cli.out.empty()) return cli.out;
  if (root.empty()) return cfg.dir.empty() ? fs::path("runs/last") : fs::path(cfg.dir);
  const fs::path run = new_run_folder(root, run_folder_name(now));
  point_latest(root, run);
  rotate_run_folders(root, cli.keep > 0 ? cli.keep : cfg.keep);
  return run;
}

}  // namespace mint::cli
