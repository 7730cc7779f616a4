// sdk::make_source: fixed, replay (by time and by tick, errors located in the CSV), sim, and the
// sensor plugins passing a replayed measurement through untouched.
#include <support/plugin_fixture.hpp>

#include <mint/sdk/sensor.hpp>
#include <mint/sdk/sources.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

using namespace mint;
using sdk::Result;

namespace {

struct ContextHolder {
  mint::testing::PluginHost host;
  sdk::Params params;
  sdk::CreateContext ctx{"perp.S1",  params, *host.logger, host.events, host.services, host.channels, host,
                         host.cycle, 1};
};

std::unique_ptr<sdk::DistanceSource> source_from(ContextHolder& h, const std::string& yaml) {
  return sdk::make_source(sdk::Params::parse(yaml, "<test>"), h.ctx);
}

std::string error_of(const std::string& yaml) {
  ContextHolder h;
  try {
    source_from(h, yaml);
  } catch (const sdk::ConfigError& e) {
    return e.what();
  }
  return "";
}

class ReplayFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("mint_sim_replay_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    file_ = (dir_ / "run.csv").string();
    std::ofstream out(file_);
    out << "time_s,tick,cycle_us,perp.S1.raw_mm,perp.S2.raw_mm\n"
           "0.000,0,10,150.25,90\n"
           "0.012,1,11,150.5,nan\n"
           "0.024,2,12,,91\n"
           "0.036,3,10,151.0,92\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::string file_;
};

}  // namespace

TEST(Sources, FixedIsAConstantModelInput) {
  ContextHolder h;
  auto s = source_from(h, "{ kind: fixed, distance_mm: 123.5 }");
  sdk::SourceReading r;
  EXPECT_EQ(s->read(0, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 123.5);
  EXPECT_TRUE(r.is_model_input);
}

TEST(Sources, AFixedSignalIsAWireSignalInItsUnit) {
  ContextHolder h;
  for (const auto& [key, unit] : {std::pair{"signal_V", "V"}, {"signal_mA", "mA"}, {"signal_counts", "counts"}}) {
    auto s = source_from(h, std::string("{ kind: fixed, ") + key + ": 12.25 }");
    sdk::SourceReading r;
    EXPECT_EQ(s->read(0, r), Result::ok);
    EXPECT_EQ(r.kind, sdk::SourceKind::signal);
    EXPECT_EQ(r.signal, 12.25);
    EXPECT_TRUE(std::isnan(r.distance_mm));
    EXPECT_FALSE(r.is_model_input);
    EXPECT_STREQ(s->signal_unit(), unit);
  }
}

TEST(Sources, KindsAndShapesAreChecked) {
  EXPECT_NE(error_of("fixd").find("a source given as a word must be 'sim'"), std::string::npos);
  EXPECT_NE(error_of("{ kind: laser }")
                .find("unknown source kind 'laser' (expected sim, fixed, replay, modbus_tcp or serial)"),
            std::string::npos);
  const std::string one_of =
      "a fixed source takes one of distance_mm (a true distance), signal_V, signal_mA or signal_counts (a wire signal)";
  EXPECT_NE(error_of("{ kind: fixed }").find(one_of), std::string::npos);
  EXPECT_NE(error_of("{ kind: fixed, distance_mm: 1, signal_mA: 12 }").find(one_of), std::string::npos);
  EXPECT_NE(error_of("{ kind: fixed, distance_mm: 1, file: x }").find("file: unknown key"), std::string::npos);
  EXPECT_NE(error_of("sim").find("source: sim needs a simulated world"), std::string::npos);
  EXPECT_NE(error_of("{ kind: sim }").find("source: sim needs a simulated world"), std::string::npos);
}

TEST_F(ReplayFile, ByTimeHoldsTheRowInForce) {
  ContextHolder h;
  auto s = source_from(h, "{ kind: replay, file: " + file_ + ", column: perp.S1.raw_mm }");
  sdk::SourceReading r;
  EXPECT_EQ(s->read(0, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 150.25);
  EXPECT_FALSE(r.is_model_input) << "a recorded value is already a measurement";
  EXPECT_EQ(s->read(12'000'000, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 150.5);
  EXPECT_EQ(s->read(17'000'000, r), Result::ok);  // between rows: the earlier row
  EXPECT_EQ(r.distance_mm, 150.5);
  EXPECT_EQ(s->read(24'000'000, r), Result::ok);
  EXPECT_TRUE(std::isnan(r.distance_mm)) << "an empty cell is a missing reading";
  EXPECT_EQ(s->read(36'000'000, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 151.0);
  EXPECT_EQ(s->read(-5'000'000, r), Result::no_data);
  EXPECT_EQ(s->read(100'000'000, r), Result::no_data) << "past the end of the recording";
}

TEST_F(ReplayFile, ByTick) {
  ContextHolder h;
  auto s = source_from(h, "{ kind: replay, file: " + file_ + ", column: perp.S2.raw_mm, index: tick }");
  sdk::SourceReading r;
  EXPECT_EQ(s->read(3 * 12'000'000, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 92.0);
  EXPECT_EQ(s->read(1 * 12'000'000, r), Result::ok);
  EXPECT_TRUE(std::isnan(r.distance_mm)) << "'nan' is a missing reading";
  EXPECT_EQ(s->read(4 * 12'000'000, r), Result::no_data);
}

TEST_F(ReplayFile, ErrorsNameTheFileTheColumnAndTheRow) {
  EXPECT_NE(
      error_of("{ kind: replay, file: " + file_ + ", column: perp.S9.raw_mm }").find("has no column 'perp.S9.raw_mm'"),
      std::string::npos);
  EXPECT_NE(error_of("{ kind: replay, file: /nonexistent/run.csv, column: a }").find("cannot open replay file"),
            std::string::npos);
  EXPECT_NE(
      error_of("{ kind: replay, file: " + file_ + ", column: perp.S1.raw_mm, index: row }").find("expected 'time'"),
      std::string::npos);
  std::ofstream(file_, std::ios::app) << "0.048,4,10,abc,93\n";
  const std::string bad = error_of("{ kind: replay, file: " + file_ + ", column: perp.S1.raw_mm }");
  EXPECT_NE(bad.find(file_ + ":6:12: "), std::string::npos) << bad;
  EXPECT_NE(bad.find("column 'perp.S1.raw_mm': expected a finite number, got 'abc'"), std::string::npos) << bad;
}

TEST_F(ReplayFile, SensorPassesReplayedMeasurementsThrough) {
  mint::testing::PluginHost host;
  auto s = host.make<sdk::DistanceSensor>(
      "leuze_odsl8", "{ source: { kind: replay, file: " + file_ + ", column: perp.S1.raw_mm } }", "perp.S1");
  ASSERT_EQ(s->mount({"S1", sdk::Pose::Identity(), sdk::Pose::Identity()}), Result::ok);
  sdk::DistanceSample r;
  EXPECT_EQ(s->sample(12'000'000, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 150.5) << "no second dose of noise, no quantisation";
  EXPECT_TRUE(r.valid());
  EXPECT_EQ(s->sample(24'000'000, r), Result::no_data);
  EXPECT_EQ(r.status, sdk::Validity::no_signal);
  EXPECT_TRUE(std::isnan(r.distance_mm));
}

TEST(Sources, ReplayFileIsRelativeToTheConfigFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("mint_sim_rel_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "runs");
  std::ofstream(dir / "runs" / "r.csv") << "time_s,x\n0,5\n";
  std::ofstream(dir / "cfg.yaml") << "source: { kind: replay, file: runs/r.csv, column: x }\n";
  ContextHolder h;
  const sdk::Params cfg = sdk::Params::load_file((dir / "cfg.yaml").string());
  auto s = sdk::make_source(cfg.child("source"), h.ctx);
  sdk::SourceReading r;
  EXPECT_EQ(s->read(0, r), Result::ok);
  EXPECT_EQ(r.distance_mm, 5.0);
  std::filesystem::remove_all(dir);
}
