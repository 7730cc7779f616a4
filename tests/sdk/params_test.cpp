#include <mint/sdk/names.hpp>
#include <mint/sdk/params.hpp>

#include <gtest/gtest.h>

using mint::sdk::ConfigError;
using mint::sdk::Params;
using mint::sdk::ParamSpec;
using mint::sdk::ParamType;

namespace {

// Runs `f`, expects a ConfigError, returns its message.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return {};
}

const char* kDoc =
    "a: 1.5\n"
    "b: hello\n"
    "nested:\n"
    "  xyz_mm: [1, 2, 3]\n"
    "  flag: true\n"
    "  count: 7\n"
    "items:\n"
    "  - { name: S1 }\n"
    "  - { name: S2, bad: x }\n";

}  // namespace

TEST(Params, ReadsTypedValues) {
  const Params p = Params::parse(kDoc, "cfg.yaml");
  EXPECT_DOUBLE_EQ(p.number("a"), 1.5);
  EXPECT_EQ(p.string("b"), "hello");
  const auto xyz = p.child("nested").numbers<3>("xyz_mm");
  EXPECT_DOUBLE_EQ(xyz[2], 3.0);
  EXPECT_TRUE(p.child("nested").boolean("flag"));
  EXPECT_EQ(p.child("nested").integer("count"), 7);
  EXPECT_DOUBLE_EQ(p.number_or("missing", 4.25), 4.25);
  EXPECT_EQ(p.list("items").size(), 2u);
  EXPECT_EQ(p.list("items")[1].string("name"), "S2");
}

TEST(Params, WrongTypeNamesFileLineColumnAndPath) {
  const Params p = Params::parse(kDoc, "cfg.yaml");
  EXPECT_EQ(error_of([&] { p.number("b"); }), "cfg.yaml:2:4: b: expected a finite number, got 'hello'");
  EXPECT_EQ(error_of([&] { p.child("nested").numbers<2>("xyz_mm"); }),
            "cfg.yaml:4:11: nested.xyz_mm: expected a list of 2 numbers, got 3");
  EXPECT_EQ(error_of([&] { p.child("nested").integer("flag"); }),
            "cfg.yaml:5:9: nested.flag: expected an integer, got 'true'");
}

TEST(Params, MissingKeyNamesTheParentLocation) {
  const Params p = Params::parse(kDoc, "cfg.yaml");
  EXPECT_EQ(error_of([&] { p.child("nested").number("depth_mm"); }),
            "cfg.yaml:4:3: nested.depth_mm: missing required key");
}

TEST(Params, ListElementsCarryTheirIndexInThePath) {
  const Params p = Params::parse(kDoc, "cfg.yaml");
  const auto items = p.list("items");
  EXPECT_EQ(error_of([&] { items[1].reject_unknown_keys({"name"}); }),
            "cfg.yaml:9:17: items[1].bad: unknown key (allowed here: name)");
}

TEST(Params, InvalidYamlIsLocated) {
  const std::string msg = error_of([] { Params::parse("a: [1, 2\n", "broken.yaml"); });
  EXPECT_NE(msg.find("broken.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("invalid YAML"), std::string::npos) << msg;
}

TEST(Params, NumbersRejectNonFiniteAndGarbage) {
  const Params p = Params::parse("x: .nan\ny: 1e999\nz: 12abc\n", "n.yaml");
  EXPECT_NE(error_of([&] { p.number("x"); }).find("expected a finite number"), std::string::npos);
  EXPECT_NE(error_of([&] { p.number("y"); }).find("expected a finite number"), std::string::npos);
  EXPECT_NE(error_of([&] { p.number("z"); }).find("got '12abc'"), std::string::npos);
}

TEST(Params, FilePathIsRelativeToTheConfigFile) {
  const Params p = Params::parse("pattern: patterns/fig8.yaml\nabs: /tmp/x\n", "configs/sim.yaml");
  EXPECT_EQ(p.file_path("pattern"), "configs/patterns/fig8.yaml");
  EXPECT_EQ(p.file_path("abs"), "/tmp/x");
}

TEST(Validate, SchemaErrors) {
  static constexpr ParamSpec specs[] = {
      {"noise_mm", ParamType::number, true, "mm", nullptr, "repeatability (1 sigma)", 0.0, 10.0},
      {"name", ParamType::string, false, "", nullptr, "label"},
  };
  EXPECT_NO_THROW(mint::sdk::validate(Params::parse("noise_mm: 0.2\n", "s.yaml"), specs, 2));
  EXPECT_EQ(error_of([] { mint::sdk::validate(Params::parse("noise_mm: 20\n", "s.yaml"), specs, 2); }),
            "s.yaml:1:11: noise_mm: value 20 out of range [0, 10]");
  EXPECT_EQ(error_of([] { mint::sdk::validate(Params::parse("name: x\n", "s.yaml"), specs, 2); }),
            "s.yaml:1:1: noise_mm: missing required key (number, mm): repeatability (1 sigma)");
  EXPECT_EQ(error_of([] { mint::sdk::validate(Params::parse("noise_mm: 1\nnoize: 2\n", "s.yaml"), specs, 2); }),
            "s.yaml:2:1: noize: unknown key (allowed here: noise_mm, name)");
}

namespace {
constexpr ParamSpec kWithDefaults[] = {
    {"delay_cycles", ParamType::integer, false, "cycles", "2", "transport delay", 0, 100},
    {"gain", ParamType::number, false, "", "0.5", "gain", 0.0, 1.0},
    {"mode", ParamType::string, false, "", "host", "host | internal"},
    {"enabled", ParamType::boolean, false, "", "true", "on or off"},
    {"band_deg", ParamType::number_list, false, "deg", "[0, 0.5]", "zone", 0.0, 10.0},
    {"limit_mm", ParamType::number, false, "mm", nullptr, "optional; absent = no limit", 0.0, 1e3},
};
}  // namespace

TEST(Defaults, AnOmittedKeyReadsAsItsSchemaDefault) {
  const Params p =
      mint::sdk::validate(Params::parse("gain: 0.25\n", "d.yaml"), kWithDefaults, std::size(kWithDefaults));
  EXPECT_EQ(p.integer("delay_cycles"), 2);
  EXPECT_DOUBLE_EQ(p.number("gain"), 0.25);  // the configured value wins
  EXPECT_EQ(p.string("mode"), "host");
  EXPECT_TRUE(p.boolean("enabled"));
  EXPECT_EQ((p.numbers<2>("band_deg")), (std::array<double, 2>{0.0, 0.5}));
  EXPECT_FALSE(p.has("delay_cycles"));  // has() is what the file holds
  EXPECT_TRUE(p.is_default("delay_cycles"));
  EXPECT_FALSE(p.is_default("gain"));
  EXPECT_FALSE(p.is_default("limit_mm"));
  EXPECT_EQ(p.keys(), (std::vector<std::string>{"gain"}));
  // No default: still missing, and *_or serves such keys.
  EXPECT_EQ(error_of([&] { p.number("limit_mm"); }), "d.yaml:1:1: limit_mm: missing required key");
  EXPECT_DOUBLE_EQ(p.number_or("limit_mm", 7.0), 7.0);
  // A fallback for a key that has a schema default is the plugin's bug (two defaults).
  EXPECT_NE(error_of([&] { p.integer_or("delay_cycles", 3); }).find("its schema gives the default '2'"),
            std::string::npos);
  // Without the schema (a Params of its own) nothing is filled in.
  EXPECT_THROW(Params::parse("{}").integer("delay_cycles"), ConfigError);
  EXPECT_EQ(Params::parse("{}").with_schema(kWithDefaults).integer("delay_cycles"), 2);
}

TEST(Defaults, AnInvalidDefaultIsRefusedWithItsPlace) {
  static constexpr ParamSpec bad_range[] = {
      {"delay_cycles", ParamType::integer, false, "cycles", "200", "transport delay", 0, 100}};
  static constexpr ParamSpec bad_type[] = {{"gain", ParamType::number, false, "", "high", "gain", 0.0, 1.0}};
  static constexpr ParamSpec required_with_default[] = {{"gain", ParamType::number, true, "", "1", "gain"}};
  EXPECT_EQ(mint::sdk::default_problem(bad_range[0]), "default '200': value 200 out of range [0, 100]");
  EXPECT_EQ(mint::sdk::default_problem(bad_type[0]), "default 'high': expected a finite number, got 'high'");
  EXPECT_EQ(mint::sdk::default_problem(required_with_default[0]),
            "a required key has a default ('1'): drop one of them");
  EXPECT_EQ(mint::sdk::default_problem(kWithDefaults[0]), "");
  // validate() refuses the plugin whatever the configuration says, located at its block.
  EXPECT_EQ(
      error_of([] { mint::sdk::validate(Params::parse("x: 1\n", "d.yaml").child_or_empty("params"), bad_range, 1); }),
      "d.yaml:1:1: params.delay_cycles: the plugin's schema is wrong (not this configuration): "
      "default '200': value 200 out of range [0, 100]");
}

TEST(Params, ChoiceGivesTheIndexOrALocatedError) {
  const Params p = Params::parse("prediction: internal\nmodel: fast\n", "c.yaml");
  EXPECT_EQ(p.choice("prediction", {"host", "internal"}), 1u);
  EXPECT_EQ(error_of([&] {
              p.choice("model", {"constant_velocity", "constant_position", "none"});
            }),
            "c.yaml:2:8: model: expected constant_velocity, constant_position or none, got 'fast'");
  EXPECT_EQ(Params::parse("{}").with_schema(kWithDefaults).choice("mode", {"host", "internal"}), 0u);
}

TEST(ErrorPlace, AnOverridesPlaceIsReadBackWhateverItsValueHolds) {
  using mint::sdk::override_place;
  using mint::sdk::place_length;
  EXPECT_EQ(override_place("cycle.seed", "3"), "--set cycle.seed=3");
  EXPECT_EQ(override_place("cycle.realtime", "{ priority: 200 }"), "--set 'cycle.realtime={ priority: 200 }'");
  EXPECT_EQ(override_place("a", "it's"), "--set 'a=it'\\''s'");
  // Round trip: the place ends right where it was written, even when the value holds "': ".
  for (const char* value : {"3", "{ priority: 200 }", "it's", "x': y", "'': ''", "a=b: c", "{k: 'v: w'}"}) {
    const std::string place = override_place("modules[0].params.k", value);
    EXPECT_EQ(place_length(place + ": perp: bad value"), place.size() + 2) << value;
  }
  EXPECT_EQ(place_length("cell.yaml:31:113: perp.S1: unknown key"), std::string("cell.yaml:31:113: ").size());
  EXPECT_EQ(place_length("cell.yaml:31:113:"), std::string("cell.yaml:31:113:").size());
  // Not a place: a message that merely holds colons.
  EXPECT_EQ(place_length("cannot open /dev/ttyMINT9: No such file"), 0u);
  EXPECT_EQ(place_length("10.0.0.2:6008: connection refused"), 0u);
  EXPECT_EQ(place_length("cell.yaml:31: one field"), 0u);
  EXPECT_EQ(place_length("--set 'unterminated: x"), 0u);
  EXPECT_EQ(place_length("--set novalue"), 0u);
  EXPECT_EQ(place_length(""), 0u);
}

TEST(Names, EditDistanceAndTheNameMostLikelyMeant) {
  using mint::sdk::edit_distance;
  using mint::sdk::nearest_name;
  EXPECT_EQ(edit_distance("rise_tme_ms", "rise_time_ms"), 1u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("same", "same"), 0u);
  const std::vector<std::string> metrics{"rise_time_ms", "overshoot_pct", "settling_time_ms"};
  EXPECT_EQ(nearest_name("rise_tme_ms", metrics), "rise_time_ms");
  EXPECT_EQ(nearest_name("overshot_pct", metrics), "overshoot_pct");
  EXPECT_EQ(nearest_name("noise", metrics), std::nullopt);  // too far from any: no guess
  EXPECT_EQ(nearest_name("x", {}), std::nullopt);
  EXPECT_EQ(nearest_name("ab", {"xy", "ay"}), "ay");  // 1 edit; "xy" needs 2
}
