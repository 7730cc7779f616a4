// kuka_rsi against mint-rsi-sim's controller logic, in-process on a thread, over 127.0.0.1.
// Assertions are counts that must agree between the two sides, not timings: on a loaded machine
// some replies may be late, and then both sides must say so consistently.
#include "rsi_test_support.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/robot.hpp>
#include <rsi_sim/controller_sim.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <functional>
#include <thread>

namespace {

using namespace mint;
using rsi::testing::CollectedReport;
using rsi::testing::report_of;

struct LoopRun {
  rsi_sim::SimSummary sim;
  CollectedReport plugin;
  std::uint64_t skipped_sends = 0;
  std::uint64_t timeouts = 0;
};

// The cycle a core would run: receive, then send `delta` (skipping the send when `skip(k)`).
LoopRun run_loop(rsi_sim::SimOptions options, const sdk::Pose& delta,
                 const std::function<bool(std::uint64_t)>& skip = {},
                 const std::function<sdk::Correction(std::uint64_t)>& correction_at = {}) {
  mint::testing::PluginHost host;
  host.cycle.period_ns = options.period_ms * 1'000'000LL;
  auto robot = host.make<sdk::RobotInterface>(
      "kuka_rsi",
      "{listen: \"127.0.0.1:0\", max_step_rotation_deg: 0.1, max_step_translation_mm: 0.5, "
      "late_limit: 1000000}",
      "robot");
  EXPECT_EQ(robot->activate(), sdk::Result::ok);
  options.target = rsi::testing::listening_on(*robot);
  rsi_sim::ControllerSim sim(options);
  LoopRun run;
  std::atomic<bool> done{false};
  std::thread controller([&] {
    run.sim = sim.run();
    done.store(true);
  });
  std::uint64_t k = 0;
  sdk::RobotState state;
  while (!done.load()) {
    const sdk::Result r = robot->receive(50'000'000, state);
    if (r == sdk::Result::timeout) {
      ++run.timeouts;
      continue;
    }
    if (r != sdk::Result::ok) continue;  // e.g. stopped: keep reading so nothing queues up
    ++k;
    if (skip && skip(k)) {
      ++run.skipped_sends;
      continue;
    }
    sdk::Correction c;
    c.delta = delta;
    if (correction_at) c = correction_at(k);
    robot->send(c);
  }
  controller.join();
  // Read whatever is still queued so both sides' counts cover the same datagrams.
  while (robot->receive(20'000'000, state) != sdk::Result::timeout) {
  }
  run.plugin = report_of(*robot);
  return run;
}

rsi_sim::SimOptions base_options(int period_ms, std::uint64_t cycles) {
  rsi_sim::SimOptions o;
  o.period_ms = period_ms;
  o.cycles = cycles;
  o.late_limit = 1'000'000;  // counted, not fatal: a loaded test machine must not end the run
  o.decimals = 6;
  return o;
}

void print_figures(const char* name, const LoopRun& r) {
  std::printf(
      "[%s] cycles %llu, on time %llu, late %llu (replies after the next packet %llu, plugin "
      "superseded %.0f, unanswered %.0f) | plugin reply latency p50 %.1f us, p99 %.1f us, "
      "p99.9 %.1f us, max %.1f us | controller packet->reply p50 %.1f us, p99 %.1f us, max %.1f us\n",
      name, static_cast<unsigned long long>(r.sim.cycles), static_cast<unsigned long long>(r.sim.on_time),
      static_cast<unsigned long long>(r.sim.late),
      static_cast<unsigned long long>(r.sim.mismatched_ipoc + r.sim.after_window), r.plugin.at("superseded"),
      r.plugin.at("unanswered"), r.plugin.at("reply_latency_p50_us"), r.plugin.at("reply_latency_p99_us"),
      r.plugin.at("reply_latency_p999_us"), r.plugin.at("reply_latency_max_us"),
      r.sim.reply_time.quantile_ns(0.5) / 1e3, r.sim.reply_time.quantile_ns(0.99) / 1e3,
      static_cast<double>(r.sim.reply_time.max_ns()) / 1e3);
}

// Every cycle is either answered on time with its own IPOC or counted late; both sides agree.
void expect_consistent(const LoopRun& r) {
  const auto& s = r.sim;
  EXPECT_EQ(s.on_time + s.late, s.cycles);
  EXPECT_EQ(s.duplicate_replies, 0u) << "a packet was answered twice";
  EXPECT_EQ(s.malformed_replies, 0u);
  EXPECT_EQ(s.wrong_sen_type, 0u);
  EXPECT_EQ(s.on_time + s.mismatched_ipoc + s.after_window + s.replies_dropped, s.replies);
  // The reply to the last packet may still be on its way when the controller ends its run.
  EXPECT_LE(static_cast<double>(s.replies), r.plugin.at("replies"));
  EXPECT_GE(static_cast<double>(s.replies) + 1.0, r.plugin.at("replies"));
  EXPECT_EQ(s.corrections_applied, s.on_time);
  // The plugin's view of the controller's Delay: the count in the last packet it read.
  EXPECT_LE(r.plugin.at("late_replies"), static_cast<double>(s.late));
}

TEST(RsiLoopback, TwoThousandCyclesAt4msEchoEveryIpocAndIntegrateTheIncrements) {
  // A constant increment about the flange's x axis: after n of them the correction is a
  // rotation of n * 0.001 deg about x and a translation of n * 0.001 mm along x (closed form).
  sdk::Pose delta = sdk::Pose::Identity();
  delta.linear() = Eigen::AngleAxisd(sdk::deg2rad(0.001), sdk::Vec3::UnitX()).toRotationMatrix();
  delta.translation() = sdk::Vec3(0.001, 0, 0);
  // Every 100th packet is deliberately not answered: the controller must count it late.
  const LoopRun r = run_loop(base_options(4, 2000), delta, [](std::uint64_t k) { return k % 100 == 0; });
  print_figures("4ms x 2000", r);
  EXPECT_EQ(r.sim.stop_reason, "cycles");
  EXPECT_EQ(r.sim.cycles, 2000u);
  EXPECT_EQ(r.sim.packets_sent, 2000u);
  EXPECT_EQ(r.plugin.at("accepted"), 2000.0);
  EXPECT_EQ(r.plugin.at("ipoc_step"), 4.0);
  EXPECT_EQ(r.plugin.at("ipoc_gaps"), 0.0);
  expect_consistent(r);
  // Skipped sends show up as unanswered on the plugin side and late on the controller side.
  const double not_answered = r.plugin.at("unanswered") + r.plugin.at("superseded");
  EXPECT_GE(not_answered, static_cast<double>(r.skipped_sends));
  EXPECT_GE(static_cast<double>(r.sim.late), not_answered);
  // One in 100 of the packets the loop took (under load some are superseded, so up to 20).
  EXPECT_GT(r.skipped_sends, 0u);
  EXPECT_LE(r.skipped_sends, 20u);
  EXPECT_EQ(r.plugin.at("unanswered"), static_cast<double>(r.skipped_sends));

  const auto n = static_cast<double>(r.sim.corrections_applied);
  const sdk::Pose& total = r.sim.final_commanded;
  EXPECT_NEAR(sdk::rad2deg(sdk::rotation_angle_rad(total.linear())), 0.001 * n, 1e-6);
  EXPECT_NEAR(total.translation().x(), 0.001 * n, 1e-6);
  EXPECT_NEAR(total.translation().y(), 0.0, 1e-9);
  EXPECT_NEAR(Eigen::AngleAxisd(total.linear()).axis().x(), 1.0, 1e-9);
}

TEST(RsiLoopback, OnePercentLossBothWaysIsCountedOnBothSidesAndNothingIsCommandedTwice) {
  rsi_sim::SimOptions o = base_options(4, 1500);
  o.faults.drop_percent = 1.0;
  o.faults.drop_reply_percent = 1.0;
  o.seed = 2024;
  const LoopRun r = run_loop(o, sdk::Pose::Identity());
  print_figures("1% loss", r);
  EXPECT_EQ(r.sim.stop_reason, "cycles");
  EXPECT_GT(r.sim.dropped, 0u);
  EXPECT_GT(r.sim.replies_dropped, 0u);
  expect_consistent(r);
  // Packets lost on the way are gaps in the IPOC sequence the plugin saw (except lost ones
  // after its last packet).
  const double step = 4.0;
  const double last_sent = static_cast<double>(o.ipoc_start) + static_cast<double>(r.sim.cycles - 1) * step;
  const double lost_at_end = (last_sent - r.plugin.at("last_ipoc")) / step;
  EXPECT_EQ(r.plugin.at("ipoc_gaps"), static_cast<double>(r.sim.dropped) - lost_at_end);
  EXPECT_EQ(r.plugin.at("accepted"), static_cast<double>(r.sim.packets_sent));
  EXPECT_GE(r.sim.late, r.sim.dropped + r.sim.replies_dropped);
}

TEST(RsiLoopback, DuplicatedAndReorderedPacketsAreDroppedNotAnsweredTwice) {
  rsi_sim::SimOptions o = base_options(4, 1000);
  o.faults.duplicate_percent = 5.0;
  o.faults.reorder_percent = 5.0;
  o.seed = 7;
  const LoopRun r = run_loop(o, sdk::Pose::Identity());
  EXPECT_GT(r.sim.duplicated, 0u);
  EXPECT_GT(r.sim.reordered, 0u);
  expect_consistent(r);
  EXPECT_EQ(r.plugin.at("duplicates"), static_cast<double>(r.sim.duplicated));
  EXPECT_EQ(r.plugin.at("stale"), static_cast<double>(r.sim.reordered));
}

TEST(RsiLoopback, ASecondSenderAndGarbageAreDroppedAndCounted) {
  rsi_sim::SimOptions o = base_options(4, 800);
  o.faults.second_sender_percent = 20.0;
  o.faults.garbage_percent = 10.0;
  o.seed = 99;
  const LoopRun r = run_loop(o, sdk::Pose::Identity());
  print_figures("second sender + garbage", r);
  EXPECT_GT(r.sim.second_sender_sent, 0u);
  EXPECT_EQ(r.sim.second_sender_replies, 0u);
  EXPECT_EQ(r.plugin.at("foreign_dropped"), static_cast<double>(r.sim.second_sender_sent));
  EXPECT_EQ(r.plugin.at("rejected"), static_cast<double>(r.sim.garbage_sent));
  expect_consistent(r);
}

TEST(RsiLoopback, StopRequestedByTheCoreEndsTheControllersMotion) {
  rsi_sim::SimOptions o = base_options(12, 500);
  const LoopRun r = run_loop(o, sdk::Pose::Identity(), {}, [](std::uint64_t k) {
    sdk::Correction c;
    c.stop_requested = k >= 50;
    return c;
  });
  EXPECT_EQ(r.sim.stop_reason, "stop");
  EXPECT_EQ(r.sim.stop_replies, 1u);
  EXPECT_LT(r.sim.cycles, 500u);
}

TEST(RsiLoopback, TheControllerEnforcesItsOwnStepLimitAndRsi2IpocSteps) {
  rsi_sim::SimOptions o = base_options(4, 300);
  o.ipoc_step = 1;                  // RSI 2.x counts cycles
  o.max_step_translation_mm = 0.1;  // stricter than the plugin's 0.5
  sdk::Pose delta = sdk::Pose::Identity();
  delta.translation() = sdk::Vec3(0, 0.4, 0);
  const LoopRun r = run_loop(o, delta);
  EXPECT_EQ(r.plugin.at("ipoc_step"), 1.0);
  expect_consistent(r);
  EXPECT_EQ(r.sim.step_limit_hits, r.sim.corrections_applied);  // every one clamped to 0.1 mm
  EXPECT_NEAR(r.sim.final_commanded.translation().y(), 0.1 * static_cast<double>(r.sim.corrections_applied), 1e-6);

  o.limit_action = rsi_sim::LimitAction::stop;  // as a monitor would: the first one ends RSI
  const LoopRun stopped = run_loop(o, delta);
  EXPECT_EQ(stopped.sim.stop_reason, "correction_limit");
  EXPECT_EQ(stopped.sim.corrections_applied, 0u);
}

TEST(RsiLoopback, WithoutAnswersTheControllerStopsAtItsLateLimit) {
  rsi_sim::SimOptions o = base_options(4, 1000);
  o.late_limit = 100;
  std::string error;
  o.target = *rsi::parse_endpoint("127.0.0.1:9", error);  // nobody answers there
  rsi_sim::ControllerSim sim(o);
  const auto s = sim.run();
  EXPECT_EQ(s.stop_reason, "late_limit");
  EXPECT_EQ(s.late, 100u);
  EXPECT_EQ(s.cycles, 100u);  // the 100th unanswered packet reaches the limit
}

}  // namespace
