// sim_kuka through its plugin interface: transport delay, flange-frame composition, clipping,
// total limits, servo lag, stop, parameters, the contract. It simulates only the robot: the
// world (plane, pattern, beams) is the world plugin's (sim_plane_test.cpp).
#include <mint/testkit/robot_contract.hpp>
#include <support/plugin_fixture.hpp>

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/robot.hpp>
#include <mint/sdk/sim_world.hpp>

#include <gtest/gtest.h>

#include <map>
#include <string>

using namespace mint;
using sdk::Pose;
using sdk::Result;

namespace {

std::string config(const std::string& extra = "") {
  return "{ max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, transport_delay_cycles: 2,\n"
         "  start_flange: { xyz_mm: [1000, 0, 800], abc_deg: [0, 180, 0] }" +
         extra + " }";
}

// `text` with its first `from` replaced by `to`.
std::string swap(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

Pose rot(const sdk::Vec3& axis, double deg) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(sdk::deg2rad(deg), axis.normalized()).toRotationMatrix();
  return p;
}

sdk::Correction increment(const Pose& delta) {
  sdk::Correction c;
  c.delta = delta;
  return c;
}

struct MapSink : sdk::ReportSink {
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> texts;
  void number(std::string_view k, double v) override { numbers[std::string(k)] = v; }
  void text(std::string_view k, std::string_view v) override { texts[std::string(k)] = std::string(v); }
};

std::string creation_error(mint::testing::PluginHost& host, const std::string& yaml) {
  try {
    host.make<sdk::RobotInterface>("sim_kuka", yaml, "robot");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SimKuka, IncrementAppearsInFsollExactlyAfterTheDelay) {
  for (int delay : {1, 2, 3}) {
    SCOPED_TRACE("delay " + std::to_string(delay));
    mint::testing::PluginHost host;
    auto robot = host.make<sdk::RobotInterface>(
        "sim_kuka", swap(config(), "transport_delay_cycles: 2", "transport_delay_cycles: " + std::to_string(delay)),
        "robot");
    ASSERT_TRUE(robot);
    EXPECT_EQ(robot->limits().transport_delay_cycles, delay);
    ASSERT_EQ(robot->activate(), Result::ok);
    sdk::RobotState s;
    ASSERT_EQ(robot->receive(0, s), Result::ok);  // tick 0
    const Pose start = s.fsoll;
    const Pose delta = rot(sdk::Vec3::UnitX(), 0.05);
    ASSERT_EQ(robot->send(increment(delta)), Result::ok);  // sent at tick 0
    for (int k = 1; k < delay; ++k) {
      ASSERT_EQ(robot->receive(0, s), Result::ok);
      EXPECT_TRUE(s.fsoll.isApprox(start, 1e-15)) << "tick " << k << ": still in flight";
      ASSERT_EQ(robot->send(sdk::Correction::zero()), Result::ok);
    }
    ASSERT_EQ(robot->receive(0, s), Result::ok);  // tick = delay
    EXPECT_EQ(s.ipoc, static_cast<std::uint64_t>(delay));
    EXPECT_TRUE(s.fsoll.isApprox(start * delta, 1e-12)) << "applied at tick " << delay;
    EXPECT_TRUE(s.fist.isApprox(s.fsoll, 1e-15)) << "no servo lag configured";
  }
}

TEST(SimKuka, IncrementsComposeInTheFlangeFrame) {
  // The flange points down (B = 180): a rotation about the flange's x axis is a rotation about
  // BASE x too, but one about the flange's z is about BASE -z. FSOLL <- FSOLL * delta.
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>("sim_kuka", config(), "robot");
  ASSERT_EQ(robot->activate(), Result::ok);
  sdk::RobotState s;
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  const Pose start = s.fsoll;
  Pose delta = rot(sdk::Vec3::UnitZ(), 0.08);
  delta.translation() = sdk::Vec3(0.1, 0.2, 0.3);
  ASSERT_EQ(robot->send(increment(delta)), Result::ok);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(robot->receive(0, s), Result::ok);
    ASSERT_EQ(robot->send(sdk::Correction::zero()), Result::ok);
  }
  // Closed form: R = R_start * Rz(0.08 deg); the flange's +z is BASE -z here.
  const sdk::Mat3 expected = start.linear() * Eigen::AngleAxisd(sdk::deg2rad(0.08), sdk::Vec3::UnitZ());
  EXPECT_LT(sdk::rotation_angle_rad(s.fsoll.linear().transpose() * expected), 1e-12);
  const sdk::Mat3 in_base = s.fsoll.linear() * start.linear().transpose();
  EXPECT_NEAR(Eigen::AngleAxisd(in_base).axis().z(), -1.0, 1e-9);
  // The translation is along the flange axes: flange x = BASE -x, y = y, z = -z (B = 180).
  EXPECT_NEAR(s.fsoll.translation().x(), 1000.0 - 0.1, 1e-9);
  EXPECT_NEAR(s.fsoll.translation().y(), 0.2, 1e-9);
  EXPECT_NEAR(s.fsoll.translation().z(), 800.0 - 0.3, 1e-9);
}

TEST(SimKuka, ClipsAtTheStepLimitsAndCountsIt) {
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>("sim_kuka", config(), "robot");
  ASSERT_EQ(robot->activate(), Result::ok);
  EXPECT_NEAR(robot->limits().max_step_rotation_rad, sdk::deg2rad(0.1), 1e-15);
  EXPECT_EQ(robot->limits().max_step_translation_mm, 0.5);
  sdk::RobotState s;
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  const Pose start = s.fsoll;
  const sdk::Vec3 axis = sdk::Vec3(1, 1, 0).normalized();
  ASSERT_EQ(robot->send(increment(rot(axis, 0.35))), Result::ok);
  const sdk::ChannelId clipped = host.channels.find("robot.step_clipped");
  ASSERT_NE(clipped, sdk::kNoChannel);
  EXPECT_EQ(host.channels.get(clipped), 1.0);
  for (int i = 0; i < 2; ++i) {
    ASSERT_EQ(robot->receive(0, s), Result::ok);
    ASSERT_EQ(robot->send(sdk::Correction::zero()), Result::ok);
  }
  EXPECT_EQ(host.channels.get(clipped), 0.0);
  const Eigen::AngleAxisd applied(start.linear().transpose() * s.fsoll.linear());
  EXPECT_NEAR(sdk::rad2deg(applied.angle()), 0.1, 1e-9);
  EXPECT_NEAR(applied.axis().dot(axis), 1.0, 1e-9);

  Pose shift = Pose::Identity();
  shift.translation() = sdk::Vec3(0, 0, 2.0);
  ASSERT_EQ(robot->send(increment(shift)), Result::ok);
  MapSink sink;
  robot->report(sink);
  EXPECT_EQ(sink.numbers["clipped_steps"], 2.0);
  EXPECT_NEAR(sink.numbers["max_step_rotation_deg_requested"], 0.35, 1e-9);
}

TEST(SimKuka, TotalLimitRejectsIncrementsBeyondIt) {
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>("sim_kuka", config(", max_total_rotation_deg: 0.25"), "robot");
  ASSERT_EQ(robot->activate(), Result::ok);
  sdk::RobotState s;
  Pose start;
  for (int k = 0; k < 10; ++k) {
    ASSERT_EQ(robot->receive(0, s), Result::ok);
    if (k == 0) start = s.fsoll;
    ASSERT_EQ(robot->send(increment(rot(sdk::Vec3::UnitY(), 0.1))), Result::ok);
  }
  const double total = sdk::rad2deg(sdk::rotation_angle_rad(start.linear().transpose() * s.fsoll.linear()));
  EXPECT_NEAR(total, 0.2, 1e-9) << "two steps fit under 0.25 deg, the third would not";
  MapSink sink;
  robot->report(sink);
  EXPECT_GE(sink.numbers["total_limit_rejections"], 1.0);
}

TEST(SimKuka, ServoLagIsFirstOrder) {
  // servo_lag_ms = 24 with a 12 ms cycle: after n cycles FIST has covered 1 - exp(-n/2) of a
  // step of FSOLL; 63 % after 2 cycles (one time constant).
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>(
      "sim_kuka", swap(config(", servo_lag_ms: 24"), "max_step_translation_mm: 0.5", "max_step_translation_mm: 50"),
      "robot");
  ASSERT_EQ(robot->activate(), Result::ok);
  sdk::RobotState s;
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  Pose step = Pose::Identity();
  step.translation() = sdk::Vec3(10, 0, 0);  // flange x = BASE -x here
  ASSERT_EQ(robot->send(increment(step)), Result::ok);
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  ASSERT_EQ(robot->receive(0, s), Result::ok);  // tick 2: FSOLL moved, FIST moved once
  EXPECT_NEAR(1000.0 - s.fsoll.translation().x(), 10.0, 1e-9);
  EXPECT_NEAR(1000.0 - s.fist.translation().x(), 10.0 * (1 - std::exp(-0.5)), 1e-9);
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  EXPECT_NEAR(1000.0 - s.fist.translation().x(), 10.0 * (1 - std::exp(-1.0)), 1e-9);
}

TEST(SimKuka, OffersNoWorldAndReportsTimeAndTick) {
  // The plane is not the robot's: no "sim_world" service; the state carries the time (stamp) and
  // the tick (IPOC) the world is advanced with.
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>("sim_kuka", config(), "robot");
  EXPECT_EQ(host.services.find<sdk::SimWorld>(), nullptr);
  ASSERT_EQ(robot->activate(), Result::ok);
  sdk::RobotState s;
  for (std::uint64_t k = 0; k < 3; ++k) {
    ASSERT_EQ(robot->receive(0, s), Result::ok);
    EXPECT_EQ(s.ipoc, k);
    EXPECT_EQ(s.stamp_ns, static_cast<sdk::TimeNs>(k) * 12'000'000);
    ASSERT_EQ(robot->send(sdk::Correction::zero()), Result::ok);
  }
  for (int k = 0; k < 400; ++k) ASSERT_EQ(robot->receive(0, s), Result::ok) << "no pattern ends a robot";
}

TEST(SimKuka, StopAndGarbage) {
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>("sim_kuka", config(), "robot");
  sdk::RobotState s;
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  EXPECT_EQ(robot->send(increment(rot(sdk::Vec3::UnitX(), 0.01))), Result::not_configured)
      << "no increments before activate()";
  ASSERT_EQ(robot->activate(), Result::ok);
  Pose skew = Pose::Identity();
  skew.linear()(0, 1) = 0.3;  // not a rotation
  EXPECT_EQ(robot->send(increment(skew)), Result::invalid_input);
  const Pose start = s.fsoll;
  for (int i = 0; i < 3; ++i) ASSERT_EQ(robot->receive(0, s), Result::ok);
  EXPECT_TRUE(s.fsoll.isApprox(start, 0.0)) << "a refused command never moves the robot";
  EXPECT_EQ(robot->stop(), Result::ok);
  EXPECT_EQ(robot->receive(0, s), Result::stopped);
  EXPECT_EQ(robot->send(sdk::Correction::zero()), Result::stopped);
}

TEST(SimKuka, ParametersAreCheckedWithClearMessages) {
  mint::testing::PluginHost host;
  const std::string no_limit =
      creation_error(host, "{ max_step_translation_mm: 0.5, start_flange: { xyz_mm: [0,0,0], abc_deg: [0,0,0] } }");
  EXPECT_NE(no_limit.find("max_step_rotation_deg: missing required key"), std::string::npos) << no_limit;
  const std::string zero =
      creation_error(host, swap(config(), "max_step_rotation_deg: 0.1", "max_step_rotation_deg: 0"));
  EXPECT_NE(zero.find("must be > 0"), std::string::npos) << zero;
  // The world is a plugin of its own now: a `world:` here is refused, located.
  const std::string world = creation_error(host, config(", world: { plane: { xyz_mm: [0,0,100], abc_deg: [0,0,0] } }"));
  EXPECT_NE(world.find("world: unknown key"), std::string::npos) << world;
  const std::string delay =
      creation_error(host, swap(config(), "transport_delay_cycles: 2", "transport_delay_cycles: 0"));
  EXPECT_NE(delay.find("transport_delay_cycles"), std::string::npos) << delay;
}

TEST(SimKuka, PublishesItsChannels) {
  mint::testing::PluginHost host;
  auto robot = host.make<sdk::RobotInterface>("sim_kuka", config(), "robot");
  for (const char* name : {"robot.step_rotation_deg", "robot.step_clipped", "robot.clipped_steps"})
    EXPECT_NE(host.channels.find(name), sdk::kNoChannel) << name;
  EXPECT_EQ(host.channels.size(), 3u) << "the plane and the flange poses are the world's columns";
  sdk::RobotState s;
  ASSERT_EQ(robot->receive(0, s), Result::ok);
  EXPECT_NEAR(s.fist.translation().z(), 800.0, 1e-9);
}

TEST(SimKuka, MeetsTheRobotContract) {
  mint::testing::PluginHost host;
  auto robot =
      host.make<sdk::RobotInterface>("sim_kuka", config(", servo_lag_ms: 30, max_total_rotation_deg: 5"), "robot");
  ASSERT_TRUE(robot);
  testkit::RobotContractOptions opt;
  opt.allocations = testkit::alloc_counter_probe();
  testkit::check_robot_contract(*robot, opt);
}
