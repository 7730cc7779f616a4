// Where `mint run` writes: --out, --run-root (a new folder per run, `latest`, rotation), the
// configuration's record: block.
#include <mint/cli/run_dir.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

namespace fs = std::filesystem;
using namespace mint::cli;

namespace {
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("mint_run_dir_" + std::to_string(::getpid()));
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};
constexpr std::time_t k20261218_103610 = 1797590170;  // 2026-12-18 10:36:10 UTC
}  // namespace

TEST(RunDir, FolderNamesAreUtcTimestamps) {
  EXPECT_EQ(run_folder_name(k20261218_103610), "20261218T103610Z");
  EXPECT_TRUE(is_run_folder_name("20261218T103610Z"));
  EXPECT_TRUE(is_run_folder_name("20261218T103610Z-2"));
  EXPECT_FALSE(is_run_folder_name("latest"));
  EXPECT_FALSE(is_run_folder_name("calibration"));
  EXPECT_FALSE(is_run_folder_name("20261218T103610"));
}

TEST(RunDir, OutWinsThenRunRootThenRecordDirThenRecordRootThenRunsLast) {
  TempDir t;
  EXPECT_EQ(choose_run_dir({"a", "", 0}, {"b", "", 0}, 0), fs::path("a"));
  EXPECT_EQ(choose_run_dir({}, {"b", "", 0}, 0), fs::path("b"));
  EXPECT_EQ(choose_run_dir({}, {}, 0), fs::path("runs/last"));
  EXPECT_EQ(choose_run_dir({"", (t.path / "cli").string(), 0}, {"b", "", 0}, k20261218_103610),
            t.path / "cli" / "20261218T103610Z");
  EXPECT_EQ(choose_run_dir({}, {"", (t.path / "cfg").string(), 0}, k20261218_103610),
            t.path / "cfg" / "20261218T103610Z");
  EXPECT_THROW(choose_run_dir({"a", "b", 0}, {}, 0), std::runtime_error);
  EXPECT_THROW(choose_run_dir({"", "", 5}, {"b", "", 0}, 0), std::runtime_error);  // --keep without a root
}

TEST(RunDir, EachRunUnderARootGetsANewFolderAndLatestPointsAtIt) {
  TempDir t;
  const RunDirChoice cli{"", t.path.string(), 0};
  const fs::path a = choose_run_dir(cli, {}, k20261218_103610);
  const fs::path b = choose_run_dir(cli, {}, k20261218_103610);  // the same second
  const fs::path c = choose_run_dir(cli, {}, k20261218_103610 + 60);
  EXPECT_EQ(a.filename(), "20261218T103610Z");
  EXPECT_EQ(b.filename(), "20261218T103610Z-2");
  EXPECT_EQ(c.filename(), "20261218T103710Z");
  EXPECT_TRUE(fs::is_directory(a) && fs::is_directory(b) && fs::is_directory(c));
  EXPECT_EQ(fs::read_symlink(t.path / "latest"), fs::path("20261218T103710Z"));
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{a, b, c}));
}

TEST(RunDir, RotationKeepsTheNewestRunsAndTouchesNothingElse) {
  TempDir t;
  fs::create_directories(t.path / "notes");
  std::ofstream(t.path / "notes" / "keep.txt") << "not a run\n";
  std::vector<fs::path> runs;
  for (int i = 0; i < 5; ++i) {
    runs.push_back(choose_run_dir({"", t.path.string(), 3}, {}, k20261218_103610 + 3600 * i));
    std::ofstream(runs.back() / "run.csv") << "time_s\n0\n";
  }
  // The newest has no cycle yet: it does not count, until the end of its run rotates again.
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{runs[1], runs[2], runs[3], runs[4]}));
  EXPECT_EQ(rotate_after_run({"", t.path.string(), 3}, {}), (std::vector<fs::path>{runs[1]}));
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{runs[2], runs[3], runs[4]}));
  EXPECT_FALSE(fs::exists(runs[0]));
  EXPECT_TRUE(fs::exists(t.path / "notes" / "keep.txt"));
  EXPECT_EQ(fs::read_symlink(t.path / "latest"), runs[4].filename());
  // keep from the configuration when the command line gives none
  const fs::path last = choose_run_dir({"", t.path.string(), 0}, {"", "", 1}, k20261218_103610 + 3600 * 9);
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{runs[4], last}));
  std::ofstream(last / "run.csv") << "time_s\n0\n";
  rotate_after_run({"", t.path.string(), 0}, {"", t.path.string(), 1});
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{last}));
  EXPECT_TRUE(rotate_run_folders(t.path, 0).empty());  // 0: keep everything
}

// Starts without a cycle (the controller never sent a packet) do not push a real run out of keep.
TEST(RunDir, RunsWithoutACycleDoNotCountTowardKeep) {
  TempDir t;
  const fs::path real = choose_run_dir({"", t.path.string(), 2}, {}, k20261218_103610);
  std::ofstream(real / "summary.json") << "{\n  \"cycles\": 49625,\n  \"stop_reason\": \"completed\"\n}\n";
  const fs::path killed = choose_run_dir({"", t.path.string(), 2}, {}, k20261218_103610 + 60);
  std::ofstream(killed / "run.csv") << "time_s,a\n0,1\n0.012,2\n";  // kill -9: rows, no summary
  std::vector<fs::path> empty;
  for (int i = 0; i < 3; ++i) {
    empty.push_back(choose_run_dir({"", t.path.string(), 2}, {}, k20261218_103610 + 120 + 60 * i));
    std::ofstream(empty.back() / "summary.json") << "{\n  \"cycles\": 0,\n  \"stop_reason\": \"interrupted\"\n}\n";
  }
  // Every empty run but the newest went; keep 2 counts the two real runs.
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{real, killed, empty[2]}));
  rotate_after_run({"", t.path.string(), 2}, {});  // the newest ended empty: still no count
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{real, killed, empty[2]}));
  EXPECT_TRUE(is_empty_run(empty[2]));
  EXPECT_FALSE(is_empty_run(killed));
  EXPECT_FALSE(is_empty_run(real));
  EXPECT_TRUE(is_empty_run(t.path / "no_such_run"));
}
