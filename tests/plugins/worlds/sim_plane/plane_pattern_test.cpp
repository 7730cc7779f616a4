// The pattern reader: timeline, orientation at given times (closed forms), errors located.
#include <plane_pattern.hpp>

#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

using namespace mint;
using sim::PlanePattern;

namespace {

const std::string kStepPattern =
    std::string(MINT_SOURCE_DIR) + "/tests/plugins/worlds/sim_plane/data/step_pattern.yaml";

constexpr sdk::TimeNs ms(double v) { return static_cast<sdk::TimeNs>(v * 1e6); }

double angle_between_deg(const sdk::Mat3& a, const sdk::Mat3& b) {
  return sdk::rad2deg(sdk::rotation_angle_rad(a.transpose() * b));
}

sdk::Mat3 abc_deg(double a, double b, double c) {
  return sdk::rotation_from_abc_rad(sdk::deg2rad(a), sdk::deg2rad(b), sdk::deg2rad(c));
}

PlanePattern parse(const std::string& yaml) {
  return PlanePattern::from_params(sdk::Params::parse(yaml, "pattern.yaml"));
}

std::string error_of(const std::string& yaml) {
  try {
    parse(yaml);
  } catch (const sdk::ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(PlanePattern, ReadsTheFileTimeline) {
  const PlanePattern p = PlanePattern::load(kStepPattern);
  ASSERT_EQ(p.segments().size(), 3u);
  EXPECT_EQ(p.duration_ns(), ms(3000));
  EXPECT_EQ(p.hold_start_ns(0), 0);
  EXPECT_EQ(p.hold_start_ns(1), ms(1500));
  EXPECT_EQ(p.hold_start_ns(2), ms(2500));
  EXPECT_EQ(p.segments()[0].label, "origin");
  EXPECT_EQ(p.segments()[1].transition_ns, ms(500));
  EXPECT_EQ(p.segments()[2].transition_ns, 0);  // the file's default: a step
  EXPECT_EQ(p.segments()[2].hold_ns, ms(500));
  EXPECT_NEAR(p.segments()[2].abc_rad.z(), sdk::deg2rad(-3.0), 1e-15);
}

TEST(PlanePattern, OrientationAtGivenTimes) {
  const PlanePattern p = PlanePattern::load(kStepPattern);
  // Holding the origin.
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(999)), sdk::Mat3::Identity()), 1e-12);
  // A quarter into the 0.5 s slerp from B = 0 to B = 2 deg: a rotation of 0.5 deg about y.
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(1125)), abc_deg(0, 0.5, 0)), 1e-9);
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(1250)), abc_deg(0, 1.0, 0)), 1e-9);
  // Holding B = 2.
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(1500)), abc_deg(0, 2, 0)), 1e-12);
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(2499)), abc_deg(0, 2, 0)), 1e-12);
  // The step to (B, C) = (2, -3) happens at 2.5 s exactly.
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(2500)), abc_deg(0, 2, -3)), 1e-12);
  // After the end the last segment is held, and the phase says it ended.
  EXPECT_LT(angle_between_deg(p.rotation_at(ms(10000)), abc_deg(0, 2, -3)), 1e-12);
  EXPECT_FALSE(p.phase_at(ms(2999)).ended);
  EXPECT_TRUE(p.phase_at(ms(3000)).ended);
}

TEST(PlanePattern, PhaseDuringTransition) {
  const PlanePattern p = PlanePattern::load(kStepPattern);
  const auto ph = p.phase_at(ms(1100));
  EXPECT_EQ(ph.from, 0u);
  EXPECT_EQ(ph.to, 1u);
  EXPECT_NEAR(ph.fraction, 0.2, 1e-12);
  const auto hold = p.phase_at(ms(2000));
  EXPECT_EQ(hold.from, 1u);
  EXPECT_EQ(hold.to, 1u);
  EXPECT_EQ(hold.fraction, 1.0);
}

TEST(PlanePattern, IsAPureFunctionOfTime) {
  const PlanePattern p = PlanePattern::load(kStepPattern);
  std::vector<sdk::TimeNs> times;
  for (sdk::TimeNs t = 0; t < ms(3500); t += ms(7)) times.push_back(t);
  std::vector<sdk::Mat3> forward;
  for (auto t : times) forward.push_back(p.rotation_at(t));
  std::mt19937 rng(3);
  std::vector<std::size_t> order(times.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  for (auto i : order) EXPECT_EQ(p.rotation_at(times[i]), forward[i]) << "t = " << times[i];
}

TEST(PlanePattern, SegmentHoldDefaultsToTheFileDefault) {
  const auto p = parse("pattern: 1\nhold_s: 2\nsegments:\n  - { abc_deg: [0, 0, 0] }\n  - { abc_deg: [0, 1, 0] }\n");
  EXPECT_EQ(p.duration_ns(), ms(4000));
  EXPECT_EQ(p.segments()[1].transition_ns, 0);
}

TEST(PlanePattern, ErrorsAreLocatedAndSayWhatIsWrong) {
  EXPECT_NE(error_of("pattern: 2\nhold_s: 1\nsegments: [ { abc_deg: [0, 0, 0] } ]\n")
                .find("unsupported pattern format version 2"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 0, 0] }\n")
                .find("segment has no hold_s and the pattern gives no default hold_s"),
            std::string::npos);
  const std::string unknown = error_of("pattern: 1\nhold_s: 1\nsegments:\n  - { abc_deg: [0, 0, 0], holds: 3 }\n");
  EXPECT_NE(unknown.find("pattern.yaml:4:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("segments[0].holds: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(
      error_of("pattern: 1\nhold_s: 1\nsegments:\n  - { abc_deg: [0, 0] }\n").find("expected a list of 3 numbers"),
      std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nhold_s: 1\nsegments: []\n").find("at least one segment"), std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nhold_s: 0\nsegments: [ { abc_deg: [0, 0, 0] } ]\n").find("lasts no time"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nhold_s: -1\nsegments: [ { abc_deg: [0, 0, 0] } ]\n").find("out of range"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nhold_s: 1\nsegments: [ { abc_deg: [0, 190, 0] } ]\n").find("[-180, 180]"),
            std::string::npos);
  try {
    PlanePattern::load("/nonexistent/pattern.yaml");
    FAIL() << "a missing file must throw";
  } catch (const sdk::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/pattern.yaml"), std::string::npos);
  }
}

TEST(PlanePattern, ShippedPatternsLoad) {
  // Every pattern shipped in configs/patterns must be readable by this reader.
  const std::filesystem::path dir = std::filesystem::path(MINT_SOURCE_DIR) / "configs" / "patterns";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no configs/patterns yet";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    SCOPED_TRACE(entry.path().string());
    const PlanePattern p = PlanePattern::load(entry.path().string());
    EXPECT_GT(p.duration_ns(), 0);
    EXPECT_FALSE(p.segments().empty());
  }
  EXPECT_GT(files, 0);
}
