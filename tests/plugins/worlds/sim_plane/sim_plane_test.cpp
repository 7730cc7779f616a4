// The world plugin sim_plane through its interface: the service it offers, beams cast from the
// FIST it is advanced with, the pattern and its end, the clocks (stamp, IPOC), the truth in a
// report frame (closed form), its channels, its parameters, the world contract. Driven as the
// runtime drives it: the robot's receive(), then advance() with the reported state.
#include <mint/testkit/world_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/robot.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

using namespace mint;
using sdk::Pose;
using sdk::Result;

namespace {

const std::string kStepPattern =
    std::string(MINT_SOURCE_DIR) + "/tests/plugins/worlds/sim_plane/data/step_pattern.yaml";

// The plane 150 mm below a flange at z = 800 that points down (both B = 180), no noise.
std::string world_config(const std::string& extra = "") {
  return "{ plane: { xyz_mm: [1000, 0, 650], abc_deg: [0, 180, 0] }, actuation_noise_deg: 0" + extra + " }";
}
const std::string kRobot =
    "{ max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, transport_delay_cycles: 2,\n"
    "  start_flange: { xyz_mm: [1000, 0, 800], abc_deg: [0, 180, 0] } }";

Pose rot(const sdk::Vec3& axis, double deg) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(sdk::deg2rad(deg), axis.normalized()).toRotationMatrix();
  return p;
}

struct MapSink : sdk::ReportSink {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  void number(std::string_view k, double v) override { numbers[std::string(k)] = v; }
  void text(std::string_view k, std::string_view v) override { texts[std::string(k)] = std::string(v); }
};

// A world and sim_kuka in one host, the world first (as the runtime creates them).
struct WorldAndRobot {
  mint::testing::PluginHost host;
  sdk::Owned<sdk::World> world{nullptr, sdk::PluginDeleter{}};
  sdk::Owned<sdk::RobotInterface> robot{nullptr, sdk::PluginDeleter{}};
  const sdk::SimWorld* sim = nullptr;
  sdk::RobotState state;

  explicit WorldAndRobot(const std::string& world_params, sdk::TimeNs period_ns = 12'000'000) {
    host.cycle.period_ns = period_ns;
    world = host.make<sdk::World>("sim_plane", world_params, "world");
    robot = host.make<sdk::RobotInterface>("sim_kuka", kRobot, "robot");
    sim = host.services.find<sdk::SimWorld>();
  }
  // One cycle's receive and advance.
  Result tick() {
    const Result r = robot->receive(0, state);
    if (r != Result::ok) return r;
    return world->advance(state);
  }
  double channel(const std::string& name) const { return host.channels.get(host.channels.find(name)); }
};

std::string creation_error(const std::string& yaml) {
  mint::testing::PluginHost host;
  try {
    host.make<sdk::World>("sim_plane", yaml, "world");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SimPlane, RegistersTheWorldAndCastsBeamsFromTheTrueFlange) {
  WorldAndRobot w(world_config());
  ASSERT_NE(w.sim, nullptr) << "sim_plane registers \"sim_world\" in its constructor";
  ASSERT_EQ(w.world->activate(), Result::ok);
  ASSERT_EQ(w.robot->activate(), Result::ok);
  ASSERT_EQ(w.tick(), Result::ok);
  // Flange 150 mm above the plane, both pointing down: a beam from the flange origin along z.
  sdk::Beam beam;
  EXPECT_NEAR(w.sim->cast_beam_mm(beam), 150.0, 1e-9);
  beam.origin_mm = sdk::Vec3(100, 0, 20);
  EXPECT_NEAR(w.sim->cast_beam_mm(beam), 130.0, 1e-9);
  // Tilt the flange by 0.1 deg about its y axis: the beam at flange x = 100 reads, by the plane
  // equation, s = (h + x sin(t)) / cos(t) with h = 150 from the flange origin, t = 0.1 deg.
  sdk::Correction c;
  c.delta = rot(sdk::Vec3::UnitY(), 0.1);
  ASSERT_EQ(w.robot->send(c), Result::ok);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(w.tick(), Result::ok);
    ASSERT_EQ(w.robot->send(sdk::Correction::zero()), Result::ok);
  }
  const double t = sdk::deg2rad(0.1);
  sdk::Beam b2;
  b2.origin_mm = sdk::Vec3(100, 0, 0);
  EXPECT_NEAR(w.sim->cast_beam_mm(b2), (150.0 + 100.0 * std::sin(t)) / std::cos(t), 1e-9);
  EXPECT_TRUE(w.sim->true_flange_in_base().isApprox(w.state.fist, 1e-15));
  EXPECT_EQ(w.sim->sim_time_ns(), 2 * 12'000'000);
}

TEST(SimPlane, PlaneFollowsThePatternAndStopsAtItsEnd) {
  WorldAndRobot w(world_config(", pattern: " + kStepPattern + ", stop_at_pattern_end: true"), 10'000'000);
  ASSERT_NE(w.sim, nullptr);
  ASSERT_EQ(w.robot->activate(), Result::ok);
  const Pose origin = sdk::pose_from_kuka({1000, 0, 650, 0, 180, 0});
  ASSERT_NE(w.host.channels.find("world.pattern_b_deg"), sdk::kNoChannel);
  int ticks = 0;
  Result r = Result::ok;
  while ((r = w.tick()) == Result::ok && ticks < 1000) {
    const sdk::TimeNs t = w.sim->sim_time_ns();
    const sdk::Mat3 rel = origin.linear().transpose() * w.sim->plane_in_base().linear();
    if (t == 1'250'000'000) {  // halfway through the 0.5 s slerp to B = 2 deg
      EXPECT_LT(sdk::rotation_angle_rad(rel.transpose() *
                                        Eigen::AngleAxisd(sdk::deg2rad(1.0), sdk::Vec3::UnitY()).toRotationMatrix()),
                1e-9);
      EXPECT_NEAR(w.channel("world.pattern_b_deg"), 1.0, 1e-9);
    }
    if (t == 2'600'000'000) {
      EXPECT_NEAR(w.channel("world.pattern_b_deg"), 2.0, 1e-9);
      EXPECT_NEAR(w.channel("world.pattern_c_deg"), -3.0, 1e-9);
    }
    EXPECT_EQ(w.robot->send(sdk::Correction::zero()), Result::ok);
    ++ticks;
  }
  EXPECT_EQ(r, Result::stopped);
  EXPECT_EQ(ticks, 300) << "ticks 0..299 run; tick 300 is t = 3.0 s, the pattern's end";
  EXPECT_EQ(w.state.ipoc, 300u);
  EXPECT_TRUE(w.state.valid) << "the robot's last state is still reported";
  EXPECT_EQ(w.world->advance(w.state), Result::stopped) << "an ended world stays ended";
  MapSink sink;
  w.world->report(sink);
  EXPECT_EQ(sink.texts["pattern_ended"], "yes");
  EXPECT_NEAR(sink.numbers["time_s"], 3.0, 1e-12);
  EXPECT_NEAR(sink.numbers["pattern_duration_s"], 3.0, 1e-12);
}

TEST(SimPlane, WithoutStopAtEndTheLastSegmentIsHeld) {
  WorldAndRobot w(world_config(", pattern: " + kStepPattern + ", stop_at_pattern_end: false"), 10'000'000);
  ASSERT_EQ(w.robot->activate(), Result::ok);
  for (int k = 0; k < 400; ++k) ASSERT_EQ(w.tick(), Result::ok) << k;
  MapSink sink;
  w.world->report(sink);
  EXPECT_EQ(sink.texts["pattern_ended"], "yes");
}

TEST(SimPlane, StampClockStartsAtTheFirstStateAndNeverGoesBack) {
  mint::testing::PluginHost host;
  auto world = host.make<sdk::World>("sim_plane", world_config(), "world");
  const auto* sim = host.services.find<sdk::SimWorld>();
  sdk::RobotState s;
  s.valid = true;
  const std::pair<sdk::TimeNs, sdk::TimeNs> cases[] = {
      {5'000'000, 0}, {17'000'000, 12'000'000}, {11'000'000, 12'000'000}, {29'000'000, 24'000'000}};
  for (const auto& [stamp, expected] : cases) {
    s.stamp_ns = stamp;
    ASSERT_EQ(world->advance(s), Result::ok);
    EXPECT_EQ(sim->sim_time_ns(), expected) << "stamp " << stamp;
  }
}

TEST(SimPlane, IpocClockCountsFromTheFirstPacketAndContinuesAcrossSessions) {
  mint::testing::PluginHost host;
  host.cycle.period_ns = 12'000'000;
  auto world = host.make<sdk::World>("sim_plane", world_config(", time: ipoc"), "world");
  const auto* sim = host.services.find<sdk::SimWorld>();
  sdk::RobotState s;
  // RSI 3.x: the IPOC counts ms; the stamp (the host's receive time) is ignored.
  const std::pair<std::uint64_t, sdk::TimeNs> cases[] = {
      {5000, 0}, {5012, 12'000'000}, {5024, 24'000'000}, {7, 24'000'000}, {19, 36'000'000}};
  for (const auto& [ipoc, expected] : cases) {
    s.ipoc = ipoc;
    s.stamp_ns = static_cast<sdk::TimeNs>(ipoc) * 777;
    ASSERT_EQ(world->advance(s), Result::ok);
    EXPECT_EQ(sim->sim_time_ns(), expected) << "IPOC " << ipoc << " (7: a new RSI session continues the time)";
  }
  EXPECT_EQ(host.events.count, 0) << "IPOC step 12 x 1 ms is the cycle period: no warning";
}

TEST(SimPlane, IpocUnitScalesTheClockForRsi2AndAWrongUnitIsReported) {
  mint::testing::PluginHost host;
  host.cycle.period_ns = 12'000'000;
  auto world = host.make<sdk::World>("sim_plane", world_config(", time: ipoc, ipoc_unit_ms: 12"), "world");
  const auto* sim = host.services.find<sdk::SimWorld>();
  sdk::RobotState s;
  for (std::uint64_t ipoc : {7u, 8u, 10u}) {  // RSI 2.x counts cycles; 9 was lost
    s.ipoc = ipoc;
    ASSERT_EQ(world->advance(s), Result::ok);
  }
  EXPECT_EQ(sim->sim_time_ns(), 3 * 12'000'000);
  EXPECT_EQ(host.events.count, 0);

  mint::testing::PluginHost other;
  other.cycle.period_ns = 12'000'000;
  auto wrong = other.make<sdk::World>("sim_plane", world_config(", time: ipoc"), "world");  // 1 ms, but RSI 2.x
  for (std::uint64_t ipoc : {7u, 8u, 9u}) {
    s.ipoc = ipoc;
    ASSERT_EQ(wrong->advance(s), Result::ok);
  }
  EXPECT_EQ(other.events.count, 1) << "one warning: the world runs at another speed than the controller";
}

TEST(SimPlane, TruthInAReportFrameIsTheClosedForm) {
  // The frame 550 mm along the flange's z; the flange turned by B = 3 deg and C = -2 deg from
  // pointing at a plane whose normal is BASE z. In the frame the plane's normal is
  // n = R_f^T e_z, and the tilt convention n = (sin ry cos rx, -sin rx, cos ry cos rx) gives
  // rx = atan2(-n.y, hypot(n.x, n.z)), ry = atan2(n.x, n.z).
  mint::testing::PluginHost host;
  auto world = host.make<sdk::World>(
      "sim_plane",
      "{ plane: { xyz_mm: [0, 0, 700], abc_deg: [0, 0, 0] }, actuation_noise_deg: 0,"
      "  report_frames: { perp: { xyz_mm: [0, 0, 550] }, tool: { xyz_mm: [7, 7, 550], abc_deg: [0, 0, 0] } } }",
      "world");
  sdk::RobotState s;
  s.fist = sdk::pose_from_kuka({10, 20, 0, 0, 3, -2});
  s.fsoll = s.fist;
  s.valid = true;
  ASSERT_EQ(world->advance(s), Result::ok);
  const sdk::Vec3 n = s.fist.linear().transpose() * sdk::Vec3::UnitZ();
  const double rx = sdk::rad2deg(std::atan2(-n.y(), std::hypot(n.x(), n.z())));
  const double ry = sdk::rad2deg(std::atan2(n.x(), n.z()));
  const auto ch = [&](const char* name) { return host.channels.get(host.channels.find(name)); };
  EXPECT_NEAR(ch("world.perp.true_rx_deg"), rx, 1e-12);
  EXPECT_NEAR(ch("world.perp.true_ry_deg"), ry, 1e-12);
  EXPECT_NEAR(ch("world.tool.true_ry_deg"), ry, 1e-12) << "a frame shifted along the flange sees the same tilt";
  // For a flange B, C (A = 0) the inverse is B_plane-tilt = -B about y, and a C turn about x.
  EXPECT_NEAR(ry, -3.0, 0.01);
  EXPECT_NEAR(rx, 2.0, 0.01);
  // The frame's KUKA A, B, C in BASE are the flange's (no turn in the mount).
  EXPECT_NEAR(ch("world.perp.a_deg"), 0.0, 1e-9);
  EXPECT_NEAR(ch("world.perp.b_deg"), 3.0, 1e-9);
  EXPECT_NEAR(ch("world.perp.c_deg"), -2.0, 1e-9);
}

TEST(SimPlane, PublishesItsChannels) {
  mint::testing::PluginHost host;
  auto world =
      host.make<sdk::World>("sim_plane", world_config(", report_frames: { perp: { xyz_mm: [0, 0, 550] } }"), "world");
  const std::vector<std::string> expected{
      "world.plane_a_deg",   "world.plane_b_deg",      "world.plane_c_deg",      "world.pattern_a_deg",
      "world.pattern_b_deg", "world.pattern_c_deg",    "world.pattern_segment",  "world.flange_x_mm",
      "world.flange_y_mm",   "world.flange_z_mm",      "world.flange_a_deg",     "world.flange_b_deg",
      "world.flange_c_deg",  "world.fsoll_a_deg",      "world.fsoll_b_deg",      "world.fsoll_c_deg",
      "world.time_s",        "world.perp.true_rx_deg", "world.perp.true_ry_deg", "world.perp.a_deg",
      "world.perp.b_deg",    "world.perp.c_deg"};
  ASSERT_EQ(host.channels.names().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(host.channels.names()[i], expected[i]) << i;
  sdk::RobotState s;
  s.fist = sdk::pose_from_kuka({1000, 0, 800, 0, 180, 0});
  s.fsoll = s.fist;
  ASSERT_EQ(world->advance(s), Result::ok);
  const auto ch = [&](const char* n) { return host.channels.get(host.channels.find(n)); };
  EXPECT_NEAR(ch("world.flange_z_mm"), 800.0, 1e-9);
  // The plane's ABC describe B = 180 (ABC is not unique there: compare the rotations).
  const sdk::Mat3 plane =
      sdk::rotation_from_abc_rad(sdk::deg2rad(ch("world.plane_a_deg")), sdk::deg2rad(ch("world.plane_b_deg")),
                                 sdk::deg2rad(ch("world.plane_c_deg")));
  EXPECT_LT(sdk::rotation_angle_rad(plane.transpose() * sdk::rotation_from_abc_rad(0, sdk::deg2rad(180.0), 0)), 1e-9);
}

TEST(SimPlane, ANonFiniteFlangeIsNotTaken) {
  mint::testing::PluginHost host;
  auto world = host.make<sdk::World>("sim_plane", world_config(), "world");
  const auto* sim = host.services.find<sdk::SimWorld>();
  sdk::RobotState s;
  s.fist = sdk::pose_from_kuka({1000, 0, 800, 0, 180, 0});
  ASSERT_EQ(world->advance(s), Result::ok);
  sdk::RobotState bad = s;
  bad.fist.translation().x() = sdk::kNaN;
  bad.valid = false;
  ASSERT_EQ(world->advance(bad), Result::ok);
  EXPECT_TRUE(sim->true_flange_in_base().isApprox(s.fist, 0.0));
  EXPECT_NEAR(sim->cast_beam_mm(sdk::Beam{}), 150.0, 1e-9);
}

TEST(SimPlane, ParametersAreCheckedWithClearMessages) {
  const std::string typo = creation_error(world_config(", patern: x.yaml"));
  EXPECT_NE(typo.find("patern: unknown key"), std::string::npos) << typo;
  const std::string missing = creation_error(world_config(", pattern: /nonexistent.yaml"));
  EXPECT_NE(missing.find("/nonexistent.yaml: cannot open"), std::string::npos) << missing;
  const std::string no_plane = creation_error("{ actuation_noise_deg: 0 }");
  EXPECT_NE(no_plane.find("plane: missing required key"), std::string::npos) << no_plane;
  const std::string time = creation_error(world_config(", time: wall"));
  EXPECT_NE(time.find("time: expected stamp or ipoc, got 'wall'"), std::string::npos) << time;
  const std::string unit = creation_error(world_config(", ipoc_unit_ms: 12"));
  EXPECT_NE(unit.find("ipoc_unit_ms: only the IPOC clock uses it"), std::string::npos) << unit;
  const std::string frame = creation_error(world_config(", report_frames: { perp: { xyz_mm: [0, 0] } }"));
  EXPECT_NE(frame.find("report_frames.perp.xyz_mm"), std::string::npos) << frame;
  const std::string name = creation_error(world_config(", report_frames: { \"a.b\": { xyz_mm: [0, 0, 0] } }"));
  EXPECT_NE(name.find("frame names may use letters"), std::string::npos) << name;
}

TEST(SimPlane, MeetsTheWorldContract) {
  mint::testing::PluginHost host;
  auto world = host.make<sdk::World>(
      "sim_plane", world_config(", pattern: " + kStepPattern + ", report_frames: { perp: { xyz_mm: [0, 0, 550] } }"),
      "world");
  ASSERT_TRUE(world);
  testkit::WorldContractOptions opt;
  opt.allocations = testkit::alloc_counter_probe();
  opt.start_flange = sdk::pose_from_kuka({1000, 0, 800, 0, 180, 0});
  testkit::check_world_contract(*world, host.services, opt);
}
