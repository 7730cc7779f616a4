// kuka_rsi with the world plugin sim_plane, as the runtime drives them (receive(), then the
// world's advance() with the reported state): kuka_rsi itself carries no simulation (its old
// `world:` and `ipoc_unit_ms` keys are refused), the true flange pose is the RIst, the world's
// clock the IPOC (time: ipoc), and at the pattern's end the world stops and the controller gets
// zero and Stop for that very packet. Plus the silence rule of kuka_rsi.
#include "rsi_test_support.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/robot.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace {

using namespace mint;
using rsi::testing::RawController;
using rsi::testing::report_of;

constexpr sdk::TimeNs kWait = 1'000'000'000;  // generous: the machine may be loaded
const std::string kRobot = "{listen: \"127.0.0.1:0\", max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5}";

std::string rob(std::uint64_t ipoc, double z_mm, double b_deg = 0.0) {
  const std::string rist =
      "X=\"0\" Y=\"0\" Z=\"" + std::to_string(z_mm) + "\" A=\"0\" B=\"" + std::to_string(b_deg) + "\" C=\"0\"";
  return "<Rob Type=\"KUKA\"><RIst " + rist + "/><RSol " + rist + "/><Delay D=\"0\"/><IPOC>" + std::to_string(ipoc) +
         "</IPOC></Rob>";
}

std::string write_pattern(const std::string& name, double hold_s) {
  const auto dir = std::filesystem::path(MINT_BINARY_DIR) / "test-output" / "rsi_world";
  std::filesystem::create_directories(dir);
  const auto file = dir / name;
  std::ofstream(file) << "pattern: 1\nhold_s: " << hold_s << "\nsegments:\n  - { abc_deg: [0, 0, 0] }\n";
  return file.string();
}

// The plane 700 mm along BASE z, facing away from the flange; no actuation noise; the IPOC clock.
std::string world_params(const std::string& extra = "") {
  return "{ plane: { xyz_mm: [0, 0, 700], abc_deg: [0, 0, 0] }, actuation_noise_deg: 0, time: ipoc" + extra + " }";
}

struct KukaRsiWorldTest : ::testing::Test {
  mint::testing::PluginHost host;
  sdk::Owned<sdk::World> world{nullptr, sdk::PluginDeleter{}};
  sdk::Owned<sdk::RobotInterface> robot{nullptr, sdk::PluginDeleter{}};
  // The world first, then the robot (the runtime's order).
  void make(const std::string& w) {
    host.cycle.period_ns = 12'000'000;
    world = host.make<sdk::World>("sim_plane", world_params(w), "world");
    robot = host.make<sdk::RobotInterface>("kuka_rsi", kRobot, "robot");
  }
  const sdk::SimWorld* sim() const { return host.services.find<sdk::SimWorld>(); }
  // One cycle as the runtime runs it: receive, then advance the world from the reported state.
  sdk::Result cycle(sdk::RobotState& s, sdk::Result& world_result) {
    const sdk::Result r = robot->receive(kWait, s);
    world_result = r == sdk::Result::ok ? world->advance(s) : r;
    return r;
  }
};

std::string creation_error(const std::string& p) {
  mint::testing::PluginHost fresh;  // a failed creation may leave its channels behind
  try {
    fresh.make<sdk::RobotInterface>("kuka_rsi", p, "robot");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST_F(KukaRsiWorldTest, KukaRsiHasNoSimulationOfItsOwn) {
  const std::string world = creation_error(
      "{listen: \"127.0.0.1:0\", max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, world: { plane: {} }}");
  EXPECT_NE(world.find("world: unknown key"), std::string::npos) << world;
  const std::string unit = creation_error(
      "{listen: \"127.0.0.1:0\", max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, ipoc_unit_ms: 12}");
  EXPECT_NE(unit.find("ipoc_unit_ms: unknown key"), std::string::npos) << unit;
  // Without a world: no service, so `source: sim` sensors fail with their own clear message.
  robot = host.make<sdk::RobotInterface>("kuka_rsi", kRobot, "robot");
  EXPECT_EQ(sim(), nullptr);
}

TEST_F(KukaRsiWorldTest, TrueFlangeIsRistAndTimeFollowsTheIpoc) {
  make("");
  ASSERT_NE(sim(), nullptr);
  RawController controller(rsi::testing::listening_on(*robot));
  sdk::RobotState s;
  sdk::Result w = sdk::Result::ok;
  const sdk::Beam along_z{sdk::Vec3::Zero(), sdk::Vec3::UnitZ()};

  controller.send(rob(5000, 100.0));
  ASSERT_EQ(cycle(s, w), sdk::Result::ok);
  ASSERT_EQ(w, sdk::Result::ok);
  EXPECT_EQ(sim()->sim_time_ns(), 0);  // the first packet is t = 0
  EXPECT_NEAR(sim()->cast_beam_mm(along_z), 600.0, 1e-9);
  ASSERT_EQ(robot->send(sdk::Correction::zero()), sdk::Result::ok);

  // Two cycles later (RSI 3.x: the IPOC counts ms), the flange 3 deg about y: the beam hits the
  // plane at 600 / cos(3 deg), and the world is 24 ms on.
  controller.send(rob(5024, 100.0, 3.0));
  ASSERT_EQ(cycle(s, w), sdk::Result::ok);
  EXPECT_EQ(sim()->sim_time_ns(), 24'000'000);
  EXPECT_NEAR(sim()->cast_beam_mm(along_z), 600.0 / std::cos(sdk::deg2rad(3.0)), 1e-9);
  EXPECT_TRUE(sim()->true_flange_in_base().isApprox(s.fist, 1e-12));
  EXPECT_NEAR(sim()->plane_in_base().translation().z(), 700.0, 1e-12);
  EXPECT_NEAR(report_of(*world).at("time_s"), 0.024, 1e-12);
  EXPECT_NEAR(host.channels.get(host.channels.find("world.flange_b_deg")), 3.0, 1e-9) << "the world records RIst";
}

TEST_F(KukaRsiWorldTest, IpocUnitScalesTheClockForRsi2) {
  make(", ipoc_unit_ms: 12");
  RawController controller(rsi::testing::listening_on(*robot));
  sdk::RobotState s;
  sdk::Result w = sdk::Result::ok;
  for (std::uint64_t ipoc : {7u, 8u, 10u}) {  // RSI 2.x counts cycles; 9 was lost
    controller.send(rob(ipoc, 0.0));
    ASSERT_EQ(cycle(s, w), sdk::Result::ok);
    ASSERT_EQ(robot->send(sdk::Correction::zero()), sdk::Result::ok);
  }
  EXPECT_EQ(sim()->sim_time_ns(), 3 * 12'000'000);
}

TEST_F(KukaRsiWorldTest, AtThePatternsEndTheControllerGetsZeroAndStop) {
  make(", pattern: " + write_pattern("hold_24ms.yaml", 0.024));
  ASSERT_EQ(robot->activate(), sdk::Result::ok);
  RawController controller(rsi::testing::listening_on(*robot));
  sdk::RobotState s;
  sdk::Result w = sdk::Result::ok;
  sdk::Correction turn = sdk::Correction::zero();
  turn.delta.linear() = Eigen::AngleAxisd(sdk::deg2rad(0.05), sdk::Vec3::UnitY()).toRotationMatrix();

  for (std::uint64_t ipoc : {1000u, 1012u}) {  // t = 0 and 12 ms: inside the pattern
    controller.send(rob(ipoc, 0.0));
    ASSERT_EQ(cycle(s, w), sdk::Result::ok);
    ASSERT_EQ(w, sdk::Result::ok);
    ASSERT_EQ(robot->send(turn), sdk::Result::ok);
    const auto reply = controller.reply();
    ASSERT_TRUE(reply);
    EXPECT_FALSE(reply->stop);
    EXPECT_NEAR(reply->rkorr[4], 0.05, 1e-6);  // B
  }
  controller.send(rob(1024, 0.0));  // t = 24 ms: the pattern has ended
  ASSERT_EQ(cycle(s, w), sdk::Result::ok);
  EXPECT_EQ(w, sdk::Result::stopped) << "the world ends the run";
  EXPECT_TRUE(s.valid);
  // The runtime's shutdown after a world stop: zero with stop_requested, answering this packet.
  sdk::Correction last = sdk::Correction::zero();
  last.stop_requested = true;
  (void)robot->send(last);
  const auto reply = controller.reply();
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply->ipoc, 1024u);
  EXPECT_TRUE(reply->stop);
  for (double v : reply->rkorr) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(report_of(*robot).texts.at("stop_reason"), "stop");
  const auto r = report_of(*world);
  EXPECT_EQ(r.texts.at("pattern_ended"), "yes");
  EXPECT_NEAR(r.at("pattern_duration_s"), 0.024, 1e-12);
}

TEST_F(KukaRsiWorldTest, WithoutStopAtPatternEndTheRunGoesOn) {
  make(", pattern: " + write_pattern("hold_12ms.yaml", 0.012) + ", stop_at_pattern_end: false");
  RawController controller(rsi::testing::listening_on(*robot));
  sdk::RobotState s;
  sdk::Result w = sdk::Result::ok;
  for (std::uint64_t ipoc : {0u, 12u, 24u, 36u}) {
    controller.send(rob(ipoc, 0.0));
    ASSERT_EQ(cycle(s, w), sdk::Result::ok) << ipoc;
    ASSERT_EQ(w, sdk::Result::ok) << ipoc;
    ASSERT_EQ(robot->send(sdk::Correction::zero()), sdk::Result::ok);
  }
  EXPECT_EQ(report_of(*world).texts.at("pattern_ended"), "yes");
}

TEST_F(KukaRsiWorldTest, SilenceAfterTheSessionStartedEndsTheRun) {
  robot = host.make<sdk::RobotInterface>(
      "kuka_rsi",
      "{listen: \"127.0.0.1:0\", max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, end_after_silence_ms: 30}",
      "robot");
  RawController controller(rsi::testing::listening_on(*robot));
  sdk::RobotState s;
  // Before the first packet silence is only a timeout: the controller may not have started yet.
  EXPECT_EQ(robot->receive(60'000'000, s), sdk::Result::timeout);
  controller.send(rob(100, 0.0));
  ASSERT_EQ(robot->receive(kWait, s), sdk::Result::ok);
  ASSERT_EQ(robot->send(sdk::Correction::zero()), sdk::Result::ok);
  EXPECT_EQ(robot->receive(kWait, s), sdk::Result::stopped);  // returns after 30 ms, not kWait
  EXPECT_EQ(report_of(*robot).texts.at("stop_reason"), "controller_silent");
}

}  // namespace
