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
    std::ofstream(runs.back() / "run.csv") << "time_s\n";
  }
  EXPECT_EQ(list_run_folders(t.path), (std::vector<fs::path>{runs[2], runs[3], runs[4]}));
  EXPECT_FALSE(fs::exists(runs[0]));
  EXPECT_TRUE(fs::exists(t.path / "notes" / "keep.txt"));
  EXPECT_EQ(fs::read_symlink(t.path / "latest"), runs[4].filename());
  // keep from the configuration when the command line gives none
  choose_run_dir({"", t.path.string(), 0}, {"", "", 1}, k20261218_103610 + 3600 * 9);
  EXPECT_EQ(list_run_folders(t.path).size(), 1u);
  EXPECT_TRUE(rotate_run_folders(t.path, 0).empty());  // 0: keep everything
}
