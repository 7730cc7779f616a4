// Grids of variants (--sweep), their names and seeds.
#include <gtest/gtest.h>

#include <mint/experiment/grid.hpp>

#include <stdexcept>

using namespace mint::experiment;

TEST(Grid, SweepValuesAreYaml) {
  const SweepAxis a = parse_sweep("modules[0].params.compensator.plugin=unity_saturation,deadbeat");
  EXPECT_EQ(a.key, "modules[0].params.compensator.plugin");
  EXPECT_EQ(a.values, (std::vector<std::string>{"unity_saturation", "deadbeat"}));
  EXPECT_EQ(a.label, "compensator");
  // Lists and maps are single values; their commas do not split them.
  const SweepAxis b = parse_sweep("k.deadband_deg=[0.5,1.5],[0.2, 0.6]");
  ASSERT_EQ(b.values.size(), 2u);
  EXPECT_EQ(b.values[0], "[0.5, 1.5]");
  EXPECT_EQ(b.values[1], "[0.2, 0.6]");
  EXPECT_EQ(b.names[0], "0.5_1.5");
  EXPECT_EQ(parse_sweep("k={gain: 1}").names[0], "gain_1");
  const SweepAxis c = parse_sweep("k={gain: 0.5, tau: 2},{gain: 1}");
  ASSERT_EQ(c.values.size(), 2u);
  EXPECT_EQ(c.values[1], "{gain: 1}");
}

TEST(Grid, SweepErrorsAreLocated) {
  try {
    parse_sweep("novalue");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--sweep novalue: column 8: expected key.path=v1,v2,...");
  }
  EXPECT_THROW(parse_sweep("=1,2"), std::invalid_argument);
  EXPECT_THROW(parse_sweep("k="), std::invalid_argument);
  EXPECT_THROW(parse_sweep("k=1,,2"), std::invalid_argument);
  try {
    parse_sweep("k=[1,2");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--sweep k=[1,2: column"), std::string::npos) << e.what();
  }
}

TEST(Grid, CartesianProductNamesAndCount) {
  std::vector<SweepAxis> axes{parse_sweep("modules[0].params.compensator.params.gain=0.5,1"),
                              parse_sweep("modules[0].params.estimator.plugin=vectorial,tangent,plane_fit")};
  set_sweep_labels(axes);
  const auto v = expand_grid({"configs/prototype_sim.yaml"}, axes, {"cycle.stop_after_s=10"});
  ASSERT_EQ(v.size(), 6u);
  const std::vector<std::string> names{"gain=0.5+estimator=vectorial", "gain=0.5+estimator=tangent",
                                       "gain=0.5+estimator=plane_fit", "gain=1+estimator=vectorial",
                                       "gain=1+estimator=tangent",     "gain=1+estimator=plane_fit"};
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_EQ(v[i].name, names[i]);
  EXPECT_EQ(v[4].sets, (std::vector<std::string>{"cycle.stop_after_s=10", "modules[0].params.compensator.params.gain=1",
                                                 "modules[0].params.estimator.plugin=tangent"}));
  EXPECT_EQ(v[4].coordinates[1], (std::pair<std::string, std::string>{"estimator", "tangent"}));
  // Several configurations: the stem in front; without axes the stem alone.
  const auto w = expand_grid({"a/prototype_sim.yaml", "b/dfp_sim.yaml"}, {axes[0]}, {});
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(w[0].name, "prototype_sim+gain=0.5");
  EXPECT_EQ(w[3].name, "dfp_sim+gain=1");
  const auto x = expand_grid({"a/p.yaml", "b/p.yaml"}, {}, {});
  EXPECT_EQ(x[0].name, "p");
  EXPECT_EQ(x[1].name, "p_1");
}

TEST(Grid, LabelsLengthenUntilTheyDiffer) {
  std::vector<SweepAxis> axes{parse_sweep("modules[0].params.compensator.params.gain=1,2"),
                              parse_sweep("modules[0].params.filter.params.gain=3,4")};
  set_sweep_labels(axes);
  EXPECT_EQ(axes[0].label, "compensator.gain");
  EXPECT_EQ(axes[1].label, "filter.gain");
}

TEST(Grid, ReplicateSeedsAreBasePlusIndex) {
  EXPECT_EQ(replicate_seeds(1, 4), (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_EQ(replicate_seeds(100, 2), (std::vector<std::uint64_t>{100, 101}));
  EXPECT_TRUE(replicate_seeds(1, 0).empty());
}

TEST(Grid, ValueLabelsNameTheVariants) {
  std::vector<SweepAxis> axes{parse_sweep("modules[0].params.compensator.params.deadband_deg=[0.5,1.5],[0.2,0.6]")};
  set_sweep_labels(axes);
  // The value as written ([0.5,1.5], YAML-read to "[0.5, 1.5]") or as named (0.2_0.6).
  apply_value_labels(axes, {"[0.5,1.5]=paper", "0.2_0.6=tight bands"});
  const auto v = expand_grid({"configs/prototype_sim.yaml"}, axes, {});
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].name, "deadband_deg=paper");
  EXPECT_EQ(v[1].name, "deadband_deg=tight_bands");
  EXPECT_EQ(v[0].sets.back(), "modules[0].params.compensator.params.deadband_deg=[0.5, 1.5]");  // the value itself
  try {
    apply_value_labels(axes, {"[9,9]=x"});
    FAIL() << "an unknown value was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--label [9,9]=x: no --sweep value '[9,9]'");
  }
  EXPECT_THROW(apply_value_labels(axes, {"paper"}), std::invalid_argument);
}
