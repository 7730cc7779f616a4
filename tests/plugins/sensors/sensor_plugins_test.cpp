// The three sensor plugins through their plugin interface: presets, overrides, ranges,
// statistics, channels, parameter errors, seeds, the sim source with sim_kuka, the contract.
#include <mint/testkit/sensor_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/robot.hpp>
#include <mint/sdk/sensor.hpp>
#include <mint/sdk/world.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace mint;
using sdk::Result;
using sdk::Validity;

namespace {

constexpr sdk::TimeNs kPeriod = 12'000'000;
const char* const kSensors[] = {"banner_q50", "leuze_odsl8", "wenglor_cp08"};

std::string fixed(double d, const std::string& extra = "") {
  return "{ source: { kind: fixed, distance_mm: " + std::to_string(d) + " }" + extra + " }";
}

sdk::Owned<sdk::DistanceSensor> make(mint::testing::PluginHost& host, const std::string& plugin,
                                     const std::string& yaml, const std::string& instance = "perp.S1") {
  auto s = host.make<sdk::DistanceSensor>(plugin, yaml, instance);
  if (s) {
    EXPECT_EQ(s->mount({"S1", sdk::Pose::Identity(), sdk::Pose::Identity()}), Result::ok);
    EXPECT_EQ(s->activate(), Result::ok);
  }
  return s;
}

std::string creation_error(const std::string& plugin, const std::string& yaml) {
  mint::testing::PluginHost host;
  try {
    host.make<sdk::DistanceSensor>(plugin, yaml, "perp.S1");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

struct Sampled {
  double mean = 0, std = 0, variance_reported = 0;
  int valid = 0;
};

Sampled sample_many(sdk::DistanceSensor& s, int n) {
  double sum = 0, sum2 = 0;
  Sampled out;
  sdk::TimeNs now = 0;
  for (int i = 0; i < n; ++i) {
    sdk::DistanceSample r;
    now += kPeriod;
    s.sample(now, r);
    if (!r.valid()) continue;
    ++out.valid;
    sum += r.distance_mm;
    sum2 += r.distance_mm * r.distance_mm;
    out.variance_reported = r.variance_mm2;
  }
  out.mean = sum / out.valid;
  out.std = std::sqrt((sum2 - out.valid * out.mean * out.mean) / (out.valid - 1));
  return out;
}

}  // namespace

TEST(SensorPlugins, PresetFiguresAsDocumented) {
  mint::testing::PluginHost host;
  struct Expect {
    const char* plugin;
    const char* preset;
    double near, far, noise, response;
  };
  // The figures of the READMEs' tables (paper: S1/S3 Leuze 0.254 mm, S2 Banner 0.938 mm).
  for (const Expect& e :
       {Expect{"banner_q50", "datasheet", 50, 400, 0.5, 10}, Expect{"banner_q50", "paper", 50, 400, 0.938, 10},
        Expect{"leuze_odsl8", "datasheet", 20, 500, 0.25, 15}, Expect{"leuze_odsl8", "paper", 20, 500, 0.254, 15},
        Expect{"wenglor_cp08", "datasheet", 50, 110, 0.005, 1}, Expect{"wenglor_cp08", "paper", 50, 110, 0.005, 1}}) {
    SCOPED_TRACE(std::string(e.plugin) + " " + e.preset);
    auto s = host.make<sdk::DistanceSensor>(e.plugin, fixed(100, std::string(", preset: ") + e.preset),
                                            std::string(e.plugin) + "." + e.preset);
    const sdk::SensorSpec spec = s->spec();
    EXPECT_EQ(spec.range_near_mm, e.near);
    EXPECT_EQ(spec.range_far_mm, e.far);
    EXPECT_EQ(spec.noise_std_mm, e.noise);
    EXPECT_EQ(spec.response_time_ms, e.response);
  }
}

TEST(SensorPlugins, PaperPresetNoiseStatisticsOver1e5Samples) {
  for (const auto& [plugin, sigma] : {std::pair{"leuze_odsl8", 0.254}, std::pair{"banner_q50", 0.938}}) {
    SCOPED_TRACE(plugin);
    mint::testing::PluginHost host;
    auto s = make(host, plugin, fixed(225.0, ", preset: paper"));
    const Sampled st = sample_many(*s, 100000);
    EXPECT_EQ(st.valid, 100000);
    EXPECT_NEAR(st.std, sigma, 0.02 * sigma) << "repeatability as one standard deviation";
    EXPECT_NEAR(st.std * st.std, st.variance_reported, 0.02 * st.variance_reported);
    EXPECT_NEAR(st.mean, 225.0, 5.0 * sigma / std::sqrt(1e5))  // calibrated: no linearity error
        << "the paper preset has its systematic error removed";
  }
}

TEST(SensorPlugins, DatasheetPresetCarriesTheLinearityError) {
  // Leuze: 1.5 mm amplitude, a quarter of the way into 20..500 mm (d = 140) reads +1.5 mm.
  mint::testing::PluginHost host;
  auto s = make(host, "leuze_odsl8", fixed(140.0, ", noise_std_mm: 0, resolution_mm: 0, adc_bits: 0"));
  sdk::DistanceSample r;
  EXPECT_EQ(s->sample(kPeriod, r), Result::ok);
  EXPECT_NEAR(r.distance_mm, 141.5, 1e-9);
}

TEST(SensorPlugins, OverridesReplaceSingleFigures) {
  mint::testing::PluginHost host;
  auto s = make(host, "banner_q50",
                fixed(123.4567,
                      ", noise_std_mm: 0, linearity_mm: 0, resolution_mm: 0, adc_bits: 0,"
                      " range_near_mm: 100, range_far_mm: 200, response_time_ms: 0"));
  EXPECT_EQ(s->spec().range_near_mm, 100.0);
  EXPECT_EQ(s->spec().range_far_mm, 200.0);
  EXPECT_EQ(s->spec().noise_std_mm, 0.0);
  sdk::DistanceSample r;
  EXPECT_EQ(s->sample(kPeriod, r), Result::ok);
  EXPECT_NEAR(r.distance_mm, 123.4567, 1e-9);
}

TEST(SensorPlugins, OutOfRangeStatusesAndResults) {
  for (const char* plugin : kSensors) {
    SCOPED_TRACE(plugin);
    mint::testing::PluginHost host;
    auto near = make(host, plugin, fixed(5.0), "near");
    auto far = make(host, plugin, fixed(5000.0), "far");
    sdk::DistanceSample r;
    EXPECT_EQ(near->sample(kPeriod, r), Result::out_of_range);
    EXPECT_EQ(r.status, Validity::below_range);
    EXPECT_TRUE(std::isnan(r.distance_mm));
    EXPECT_EQ(far->sample(kPeriod, r), Result::out_of_range);
    EXPECT_EQ(r.status, Validity::above_range);
    EXPECT_TRUE(std::isnan(r.distance_mm));
    EXPECT_EQ(host.channels.get(host.channels.find("far.status")), static_cast<double>(Validity::above_range));
    EXPECT_TRUE(std::isnan(host.channels.get(host.channels.find("far.raw_mm"))));
    EXPECT_EQ(host.channels.get(host.channels.find("far.true_mm")), 5000.0);
  }
}

TEST(SensorPlugins, ChannelsCarryRawTrueStatusAndSignal) {
  mint::testing::PluginHost host;
  auto s = make(host, "leuze_odsl8", fixed(260.0, ", noise_std_mm: 0, linearity_mm: 0"), "perp.S3");
  sdk::DistanceSample r;
  ASSERT_EQ(s->sample(kPeriod, r), Result::ok);
  EXPECT_EQ(host.channels.get(host.channels.find("perp.S3.raw_mm")), r.distance_mm);
  EXPECT_EQ(host.channels.get(host.channels.find("perp.S3.true_mm")), 260.0);
  EXPECT_EQ(host.channels.get(host.channels.find("perp.S3.status")), 0.0);
  EXPECT_NEAR(host.channels.get(host.channels.find("perp.S3.signal_mA")), 12.0, 24.0 / 65536);
  auto b = make(host, "banner_q50", fixed(100.0), "perp.S2");
  auto w = make(host, "wenglor_cp08", fixed(80.0), "dfp.S1");
  EXPECT_NE(host.channels.find("perp.S2.signal_V"), sdk::kNoChannel);
  EXPECT_NE(host.channels.find("dfp.S1.signal_counts"), sdk::kNoChannel);
}

TEST(SensorPlugins, WenglorReadsWholeMicrometres) {
  mint::testing::PluginHost host;
  auto s = make(host, "wenglor_cp08", fixed(80.0));
  sdk::TimeNs now = 0;
  for (int i = 0; i < 100; ++i) {
    sdk::DistanceSample r;
    now += kPeriod;
    ASSERT_EQ(s->sample(now, r), Result::ok);
    EXPECT_NEAR(r.distance_mm * 1000.0, std::round(r.distance_mm * 1000.0), 1e-6);
    EXPECT_NEAR(r.distance_mm, 80.0, 0.05);
  }
}

TEST(SensorPlugins, SameSeedBitIdenticalOtherSeedDifferent) {
  auto run = [](std::uint64_t seed) {
    mint::testing::PluginHost host;
    host.cycle.seed = seed;
    auto s = make(host, "banner_q50", fixed(200.0));
    std::vector<double> v;
    sdk::TimeNs now = 0;
    for (int i = 0; i < 50; ++i) {
      sdk::DistanceSample r;
      now += kPeriod;
      s->sample(now, r);
      v.push_back(r.distance_mm);
    }
    return v;
  };
  EXPECT_EQ(run(7), run(7));
  EXPECT_NE(run(7), run(8));
}

TEST(SensorPlugins, ParameterErrorsAreClear) {
  EXPECT_NE(
      creation_error("banner_q50", fixed(100, ", output: digital")).find("offers voltage, current, got 'digital'"),
      std::string::npos);
  EXPECT_NE(creation_error("leuze_odsl8", fixed(100, ", preset: papper")).find("expected 'datasheet' or 'paper'"),
            std::string::npos);
  EXPECT_NE(creation_error("leuze_odsl8", "{ preset: paper }").find("source: missing required key"), std::string::npos);
  EXPECT_NE(creation_error("wenglor_cp08", fixed(100, ", range_near_mm: 200")).find("range_near_mm < range_far_mm"),
            std::string::npos);
  EXPECT_NE(creation_error("banner_q50", fixed(100, ", noise_std_mm: -1")).find("out of range"), std::string::npos);
}

TEST(SensorPlugins, SimSourceWithoutSimulatedRobotSaysSo) {
  const std::string e = creation_error("leuze_odsl8", "{ source: sim }");
  EXPECT_NE(e.find("source: sim needs a simulated world"), std::string::npos) << e;
}

TEST(SensorPlugins, SimSourceReadsTheWorldAlongTheMountedBeam) {
  // Flange 150 mm above the plane, both facing down (B = 180); the plane is tilted by 2 deg
  // (B = 178). Beams start 10 mm below the flange: S1 at (0, 0), S2 at (100, 0), S3 at (0, 85)
  // in the flange frame. Closed form: s(x) = 140 + x tan(2 deg), independent of y.
  mint::testing::PluginHost host;
  const double tilt = 2.0;
  auto world = host.make<sdk::World>(
      "sim_plane", "{ plane: { xyz_mm: [1000, 0, 650], abc_deg: [0, " + std::to_string(180.0 - tilt) + ", 0] } }",
      "world");
  auto robot = host.make<sdk::RobotInterface>(
      "sim_kuka",
      "{ max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, transport_delay_cycles: 2,"
      "  start_flange: { xyz_mm: [1000, 0, 800], abc_deg: [0, 180, 0] } }",
      "robot");
  ASSERT_EQ(robot->activate(), Result::ok);
  const std::string exact = "{ source: sim, noise_std_mm: 0, linearity_mm: 0, resolution_mm: 0, adc_bits: 0 }";
  auto s1 = host.make<sdk::DistanceSensor>("leuze_odsl8", exact, "perp.S1");
  auto s2 = host.make<sdk::DistanceSensor>("banner_q50", exact, "perp.S2");
  auto s3 = host.make<sdk::DistanceSensor>("leuze_odsl8", exact, "perp.S3");
  auto mount_at = [](double x, double y) {
    sdk::Pose p = sdk::Pose::Identity();
    p.translation() = sdk::Vec3(x, y, 10.0);
    return sdk::SensorMount{"S", p, p};
  };
  ASSERT_EQ(s1->mount(mount_at(0, 0)), Result::ok);
  ASSERT_EQ(s2->mount(mount_at(100, 0)), Result::ok);
  ASSERT_EQ(s3->mount(mount_at(0, 85)), Result::ok);
  sdk::RobotState st;
  ASSERT_EQ(robot->receive(0, st), Result::ok);
  ASSERT_EQ(world->advance(st), Result::ok);  // as the runtime does after every receive()
  sdk::DistanceSample r1, r2, r3;
  ASSERT_EQ(s1->sample(kPeriod, r1), Result::ok);
  ASSERT_EQ(s2->sample(kPeriod, r2), Result::ok);
  ASSERT_EQ(s3->sample(kPeriod, r3), Result::ok);
  const double t = sdk::deg2rad(tilt);
  EXPECT_NEAR(r1.distance_mm, 140.0, 1e-9);
  EXPECT_NEAR(r2.distance_mm, 140.0 + 100.0 * std::tan(t), 1e-9);
  EXPECT_NEAR(r3.distance_mm, 140.0, 1e-9);
  // The tangent formula (docs/conventions.md §Tilt angles) recovers the tilt from the readings.
  EXPECT_NEAR(sdk::rad2deg(std::atan((r2.distance_mm - r1.distance_mm) / 100.0)), tilt, 1e-9);
}

TEST(SensorPlugins, AllMeetTheSensorContract) {
  for (const char* plugin : kSensors) {
    SCOPED_TRACE(plugin);
    mint::testing::PluginHost host;
    int n = 0;
    testkit::SensorContractOptions opt;
    opt.allocations = testkit::alloc_counter_probe();
    opt.services = &host.services;
    testkit::check_sensor_contract(
        [&](const std::string& source) {
          return host.make<sdk::DistanceSensor>(plugin, "{source: " + source + "}", "contract" + std::to_string(n++));
        },
        opt);
  }
}

TEST(SensorPlugins, AllocationProbeSeesAllocationsInsidePluginCode) {
  // The contract's "sample() allocates nothing" means something only if the probe counts what
  // plugin libraries allocate: creating a plugin (which allocates in its constructor) must count.
  mint::testing::PluginHost host;
  const auto probe = testkit::alloc_counter_probe();
  auto warm = host.make<sdk::DistanceSensor>("leuze_odsl8", fixed(100.0), "warm");
  probe.start();
  auto s = host.make<sdk::DistanceSensor>("leuze_odsl8", fixed(100.0), "counted");
  const std::uint64_t n = probe.stop();
  EXPECT_GT(n, 0u);
}
