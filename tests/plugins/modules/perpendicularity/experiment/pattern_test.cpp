// The Fig. 8 pattern file against the paper's description, and the reader's error messages.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include <mint/experiment/pattern.hpp>
#include <mint/sdk/params.hpp>

using namespace mint::experiment;

namespace {
const std::string kFig8 = std::string(MINT_SOURCE_DIR) + "/configs/patterns/paper_fig8.yaml";

std::string error_of(const std::string& yaml) {
  try {
    parse_pattern(yaml, "p.yaml");
  } catch (const mint::sdk::ConfigError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(PaperFig8Pattern, EveryFiveSecondsOneDegreeStepsUpToFiveDegrees) {
  const auto segs = read_pattern(kFig8);
  ASSERT_EQ(segs.size(), 121u);  // 3 A values x 4 excursions x 10 holds + the final origin
  std::size_t bc_steps = 0, a_changes = 0;
  double max_bc = 0.0;
  PatternSegment prev{0, 0, 0, 0, 0};  // the origin
  for (const auto& s : segs) {
    EXPECT_DOUBLE_EQ(s.hold_s, 5.0);
    EXPECT_DOUBLE_EQ(s.transition_s, 0.0);
    max_bc = std::max({max_bc, std::abs(s.b_deg), std::abs(s.c_deg)});
    const double db = s.b_deg - prev.b_deg, dc = s.c_deg - prev.c_deg;
    if (s.a_deg != prev.a_deg) {
      ++a_changes;
      // A changes only at the origin of B and C: a new block starts square.
      EXPECT_EQ(s.b_deg, 0.0);
      EXPECT_EQ(s.c_deg, 0.0);
    }
    if (db != 0.0 || dc != 0.0) {
      ++bc_steps;
      // every change of B or C is 1 deg, or a return from 1 deg to the origin
      EXPECT_LE(std::abs(db), 1.0);
      EXPECT_LE(std::abs(dc), 1.0);
    }
    prev = s;
  }
  EXPECT_DOUBLE_EQ(max_bc, 5.0);
  EXPECT_EQ(a_changes, 3u);                           // 0 -> -15 -> +15 -> 0
  EXPECT_EQ(bc_steps, 120u);                          // 10 per excursion (0 -> 5 -> 1 is 9, plus the return to 0)
  EXPECT_DOUBLE_EQ(pattern_duration_s(segs), 605.0);  // "about 600 s"

  std::set<double> a_values;
  for (const auto& s : segs) a_values.insert(s.a_deg);
  EXPECT_EQ(a_values, (std::set<double>{-15.0, 0.0, 15.0}));
  // 40 holds with each A value (the final origin hold counts for A = 0)
  EXPECT_EQ(std::count_if(segs.begin(), segs.end(), [](auto& s) { return s.a_deg == -15.0; }), 40);
  EXPECT_EQ(std::count_if(segs.begin(), segs.end(), [](auto& s) { return s.a_deg == 15.0; }), 40);
}

TEST(PaperFig8Pattern, EachExcursionAloneTogetherUpAndDown) {
  const auto segs = read_pattern(kFig8);
  // Block A = 0: B alone up, C alone up, B = C up, B = C down (docs/experiment.md).
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(segs[i].c_deg, 0.0);
    EXPECT_EQ(segs[10 + i].b_deg, 0.0);
    EXPECT_EQ(segs[20 + i].b_deg, segs[20 + i].c_deg);
    EXPECT_GE(segs[20 + i].b_deg, 0.0);
    EXPECT_EQ(segs[30 + i].b_deg, segs[30 + i].c_deg);
    EXPECT_LE(segs[30 + i].b_deg, 0.0);
  }
  EXPECT_EQ(segs[5].b_deg, 5.0);
  EXPECT_EQ(segs[15].c_deg, 5.0);
  EXPECT_EQ(segs[35].b_deg, -5.0);
  // The blocks repeat with A = -15 and +15.
  for (int i = 0; i < 40; ++i) {
    EXPECT_EQ(segs[40 + i].a_deg, -15.0);
    EXPECT_EQ(segs[80 + i].a_deg, 15.0);
    EXPECT_EQ(segs[40 + i].b_deg, segs[i].b_deg);
    EXPECT_EQ(segs[80 + i].c_deg, segs[i].c_deg);
  }
}

TEST(PatternReader, DefaultsAndPerSegmentOverrides) {
  const auto segs = parse_pattern(
      "pattern: 1\nhold_s: 2\ntransition_s: 0.5\nsegments:\n"
      "  - { abc_deg: [0, 1, 0] }\n  - { abc_deg: [0, 2, -1], hold_s: 3, transition_s: 0 }\n");
  ASSERT_EQ(segs.size(), 2u);
  EXPECT_DOUBLE_EQ(segs[0].hold_s, 2.0);
  EXPECT_DOUBLE_EQ(segs[0].transition_s, 0.5);
  EXPECT_DOUBLE_EQ(segs[1].c_deg, -1.0);
  EXPECT_DOUBLE_EQ(segs[1].hold_s, 3.0);
  EXPECT_DOUBLE_EQ(pattern_duration_s(segs), 5.5);
}

TEST(PatternReader, ErrorsNameTheFileLineAndKey) {
  EXPECT_EQ(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 1] }\n"),
            "p.yaml:3:16: segments[0].abc_deg: expected a list of 3 numbers, got 2");
  EXPECT_NE(error_of("pattern: 2\nsegments: []\n").find("p.yaml:1:10: pattern: unsupported pattern version 2"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments: []\n").find("a pattern needs at least one segment"), std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 1, 0], hold: 5 }\n").find("segments[0].hold"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 1, 0], hold_s: -1 }\n")
                .find("p.yaml:3:35: segments[0].hold_s: value -1 out of range"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 1, x] }\n").find("segments[0].abc_deg"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 0, 0], hold_s: 0 }\n").find("must last some time"),
            std::string::npos);
  EXPECT_NE(error_of("pattern: 1\nsegments:\n  - { abc_deg: [0, 400, 0] }\n").find("outside [-180, 180]"),
            std::string::npos);
  EXPECT_THROW(read_pattern("/nonexistent/pattern.yaml"), mint::sdk::ConfigError);
}
