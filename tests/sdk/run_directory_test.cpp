// sdk::RunDirectory: run.csv's columns and summary.json's values by key, and errors that name the
// file and the key.
#include <mint/sdk/run_directory.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using mint::sdk::RunDirectory;
using mint::sdk::RunDirectoryError;

class RunDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mint_run_directory_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    std::ofstream(dir_ / "run.csv") << "time_s,stop.acted,perp.S1.raw_mm\n0.012,0,150.5\n0.024,1,nan\n";
    std::ofstream(dir_ / "summary.json")
        << R"({"cycles": 2, "stop_reason": "a module requested stop", "plugins": {"perp": {"S1.samples_valid": 1.0,)"
        << R"( "S1.model": "Leuze ODSL 8"}}})";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string error_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const RunDirectoryError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(RunDirectoryTest, ReadsColumnsAndSummaryValuesByKey) {
  const RunDirectory run(dir_);
  EXPECT_EQ(run.columns().rows(), 2u);
  EXPECT_EQ(run.columns().column("stop.acted")[1], 1.0);
  EXPECT_EQ(run.columns().column("perp.S1.raw_mm")[0], 150.5);
  EXPECT_TRUE(std::isnan(run.columns().column("perp.S1.raw_mm")[1]));
  EXPECT_EQ(run.summary_number({"cycles"}), 2.0);
  EXPECT_EQ(run.summary_number({"plugins", "perp", "S1.samples_valid"}), 1.0);
  EXPECT_EQ(run.summary_text({"plugins", "perp", "S1.model"}), "Leuze ODSL 8");
  EXPECT_EQ(run.summary_text({"stop_reason"}), "a module requested stop");
  EXPECT_TRUE(run.summary_has({"plugins", "perp"}));
  EXPECT_FALSE(run.summary_has({"plugins", "drill"}));
  EXPECT_EQ(run.summary_keys({"plugins", "perp"}), (std::vector<std::string>{"S1.samples_valid", "S1.model"}));
}

TEST_F(RunDirectoryTest, ErrorsNameTheFileAndTheKey) {
  const RunDirectory run(dir_);
  const std::string summary = (dir_ / "summary.json").string();
  EXPECT_EQ(error_of([&] {
              (void)run.summary_number({"plugins", "drill", "depth_mm"});
            }),
            summary + ": no key 'drill' on the way to plugins.drill.depth_mm (there: perp)");
  EXPECT_EQ(error_of([&] { (void)run.summary_number({"stop_reason"}); }), summary + ": stop_reason is not a number");
  EXPECT_EQ(error_of([&] { (void)run.summary_text({"plugins"}); }), summary + ": plugins is not a text");
  EXPECT_THROW((void)run.columns().column("drill.depth_mm"), mint::sdk::CsvError);

  EXPECT_EQ(error_of([&] { RunDirectory(dir_ / "absent"); }),
            (dir_ / "absent").string() + ": no such directory (a run directory of `mint run --out DIR`?)");
  fs::remove(dir_ / "summary.json");
  EXPECT_EQ(error_of([&] { RunDirectory{dir_}; }),
            summary + ": missing: not a run directory of `mint run --out DIR`, or the run did not finish");
  std::ofstream(dir_ / "summary.json") << "{\"cycles\": [1, 2";
  EXPECT_NE(error_of([&] { RunDirectory{dir_}; }).find(summary + ":1:"), std::string::npos);
}

}  // namespace

namespace {
TEST_F(RunDirectoryTest, ReadsTheRunsEventsAndNamesABadLine) {
  EXPECT_TRUE(RunDirectory(dir_).events().empty()) << "no events.jsonl: a run without events";
  std::ofstream(dir_ / "events.jsonl")
      << R"({"t_s":0.6,"level":"info","source":"core","message":"interlock \"drill.in_material == 1\" holds its modules"})"
      << "\n"
      << R"({"t_s":1.236,"level":"warn","source":"perp","message":"sensor S2: stale, {} ms old"})"
      << "\n";
  const auto events = RunDirectory(dir_).events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].t_s, 0.6);
  EXPECT_EQ(events[0].source, "core");
  EXPECT_EQ(events[0].message, "interlock \"drill.in_material == 1\" holds its modules");
  EXPECT_EQ(events[1].level, "warn");
  EXPECT_EQ(events[1].message, "sensor S2: stale, {} ms old");
  std::ofstream(dir_ / "events.jsonl", std::ios::app) << "{\"t_s\": 2}\n";
  const std::string e = error_of([&] { (void)RunDirectory(dir_).events(); });
  EXPECT_EQ(e.rfind((dir_ / "events.jsonl").string() + ":3: not an event {t_s, level, source, message}", 0), 0u) << e;
}
}  // namespace
