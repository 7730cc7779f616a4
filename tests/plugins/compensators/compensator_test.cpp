// Compensator plugins: exact saturation, tolerance zones per axis, PI anti-windup and ramp
// tracking, and a closed loop with a 2-cycle transport delay (plant written here).
#include <mint/sdk/compensator.hpp>
#include <mint/sdk/geometry.hpp>
#include <support/plugin_fixture.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

namespace {

using namespace mint;
using sdk::Vec3;

constexpr double kDeg = M_PI / 180.0;
constexpr double kDt = 0.012;

sdk::CompensatorInput input(const Vec3& predicted, const Vec3& measured, double robot_max = 0.0) {
  sdk::CompensatorInput in;
  in.error_rad = predicted;
  in.measured_error_rad = measured;
  in.period_s = kDt;
  in.max_step_rad = robot_max;
  in.delay_cycles = 2;
  return in;
}

struct Compensators : ::testing::Test {
  mint::testing::PluginHost host;
  sdk::Owned<sdk::Compensator> make(const std::string& name, const std::string& params) {
    return host.make<sdk::Compensator>(name, params);
  }
};

TEST_F(Compensators, UnitySaturationIsUnitGainBelowTheLimitAndExactAtIt) {
  auto c = make("unity_saturation", "{max_step_deg: 0.1}");
  Vec3 u;
  const Vec3 small(0.03 * kDeg, -0.05 * kDeg, 0.01 * kDeg);  // norm 0.059 deg
  ASSERT_EQ(c->compensate(input(small, small), u), sdk::Result::ok);
  EXPECT_EQ(u, small);
  const Vec3 big(3 * kDeg, 4 * kDeg, 0);
  ASSERT_EQ(c->compensate(input(big, big), u), sdk::Result::ok);
  EXPECT_NEAR((u - Vec3(0.06, 0.08, 0) * kDeg).norm(), 0.0, 1e-16);  // norm 0.1 deg, same direction
  // the robot's announced limit is smaller: it wins
  ASSERT_EQ(c->compensate(input(big, big, 0.05 * kDeg), u), sdk::Result::ok);
  EXPECT_NEAR(u.norm(), 0.05 * kDeg, 1e-16);
  // and a larger one does not raise ours
  ASSERT_EQ(c->compensate(input(big, big, 1.0 * kDeg), u), sdk::Result::ok);
  EXPECT_NEAR(u.norm(), 0.1 * kDeg, 1e-16);
}

TEST_F(Compensators, UnitySaturationDeadbandPerAxisOnTheMeasuredError) {
  auto c = make("unity_saturation", "{max_step_deg: 10, deadband_deg: [0.5, 1.5]}");
  Vec3 u;
  const Vec3 predicted(0.2 * kDeg, 0.3 * kDeg, 0.0);
  // measured inside both zones: nothing
  c->compensate(input(predicted, Vec3(0.4, 1.4, 0) * kDeg), u);
  EXPECT_EQ(u, Vec3::Zero());
  // x outside, y inside: only x, with the predicted error (unit gain)
  c->compensate(input(predicted, Vec3(-0.6, 1.4, 0) * kDeg), u);
  EXPECT_EQ(u, Vec3(0.2 * kDeg, 0, 0));
  // x inside, y outside
  c->compensate(input(predicted, Vec3(0.4, -1.6, 0) * kDeg), u);
  EXPECT_EQ(u, Vec3(0, 0.3 * kDeg, 0));
  // deadband_on: predicted tests the predicted error instead
  auto p = make("unity_saturation", "{max_step_deg: 10, deadband_deg: [0.5, 1.5], deadband_on: predicted}");
  p->compensate(input(predicted, Vec3(5, 5, 0) * kDeg), u);
  EXPECT_EQ(u, Vec3::Zero());
}

TEST_F(Compensators, MaxStepIsRequiredAndChecked) {
  for (const char* name : {"unity_saturation", "pi", "deadbeat"}) {
    try {
      make(name, std::string(name) == "pi" ? "{kp: 1, ki: 0}" : "{}");
      ADD_FAILURE() << name << " accepted a missing max_step_deg";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("max_step_deg"), std::string::npos) << e.what();
    }
    EXPECT_THROW(make(name, std::string(name) == "pi" ? "{max_step_deg: 0, kp: 1, ki: 0}" : "{max_step_deg: 0}"),
                 std::exception);
  }
  EXPECT_THROW(make("unity_saturation", "{max_step_deg: 0.1, deadband_deg: [1]}"), std::exception);
  EXPECT_THROW(make("unity_saturation", "{max_step_deg: 0.1, deadband_on: maybe}"), std::exception);
  EXPECT_THROW(make("pi", "{max_step_deg: 0.1, kp: 2, ki: 0}"), std::exception);
  EXPECT_THROW(make("pi", "{max_step_deg: 0.1, kp: 1}"), std::exception);
  EXPECT_THROW(make("deadbeat", "{max_step_deg: 0.1, gain: 0}"), std::exception);
  EXPECT_THROW(make("deadbeat", "{max_step_deg: 0.1, prediction: oracle}"), std::exception);
}

TEST_F(Compensators, PiFirstStepsAreTheClosedForm) {
  auto c = make("pi", "{max_step_deg: 10, kp: 0.5, ki: 2}");
  const Vec3 e(0.01, 0, 0);
  Vec3 u;
  c->compensate(input(e, e), u);
  EXPECT_NEAR(u.x(), 0.5 * 0.01 + 2 * 0.01 * kDt, 1e-15);  // kp e + ki * (e dt)
  c->compensate(input(e, e), u);
  EXPECT_NEAR(u.x(), 0.5 * 0.01 + 2 * 0.01 * 2 * kDt, 1e-15);
  // an invalid measurement holds the integral and commands nothing
  auto hold = input(e, e);
  hold.measurement_valid = false;
  c->compensate(hold, u);
  EXPECT_EQ(u, Vec3::Zero());
  c->compensate(input(e, e), u);
  EXPECT_NEAR(u.x(), 0.5 * 0.01 + 2 * 0.01 * 3 * kDt, 1e-15);
  c->reset();
  c->compensate(input(e, e), u);
  EXPECT_NEAR(u.x(), 0.5 * 0.01 + 2 * 0.01 * kDt, 1e-15);
}

TEST_F(Compensators, PiAntiWindupKeepsTheIntegralWhileSaturated) {
  auto c = make("pi", "{max_step_deg: 0.1, kp: 0.5, ki: 2}");
  const Vec3 e(10 * kDeg, 0, 0);
  Vec3 u;
  for (int k = 0; k < 100; ++k) {
    c->compensate(input(e, e), u);
    EXPECT_NEAR(u.norm(), 0.1 * kDeg, 1e-15);
  }
  // Without anti-windup the integral would hold 100 * dt * 10 deg and command
  // ki * 1.2 * 10 deg = 24 deg (saturated at 0.1) with no error left. With it: nothing.
  c->compensate(input(Vec3::Zero(), Vec3::Zero()), u);
  EXPECT_NEAR(u.norm(), 0.0, 1e-15);
  // integrating out of saturation is allowed: the error reversing reduces the output
  for (int k = 0; k < 10; ++k) c->compensate(input(-e * 0.001, -e * 0.001), u);
  EXPECT_LT(u.x(), 0.0);
}

// The plant: orientation (rotation vector, small angles add) that applies each increment
// `delay` cycles after it was sent; the increment sent at tick k is first seen in the measured
// pose at tick k + delay + 1. `accounted` is how many in-flight increments the host subtracts
// when it forms error_rad: all of them (delay), or only the last one as in the paper (1).
struct Loop {
  int delay = 2;
  int accounted = 2;
  Vec3 pose = Vec3::Zero();
  std::deque<Vec3> in_flight;  // oldest first
  std::vector<double> trace;   // pose.x() per tick, before the increment of that tick

  void run(sdk::Compensator& c, const Vec3& target, int ticks, double robot_max = 0.0) {
    in_flight.assign(delay, Vec3::Zero());
    for (int k = 0; k < ticks; ++k) {
      trace.push_back(pose.x());
      const Vec3 measured = target - pose;
      Vec3 predicted = measured;
      for (int i = 0; i < accounted && i < delay; ++i) predicted -= in_flight[delay - 1 - i];
      auto in = input(predicted, measured, robot_max);
      in.delay_cycles = delay;
      Vec3 u;
      ASSERT_EQ(c.compensate(in, u), sdk::Result::ok);
      in_flight.push_back(u);
      pose += in_flight.front();
      in_flight.pop_front();
    }
  }
  double overshoot_pct(double step) const {
    double peak = 0;
    for (double v : trace) peak = std::max(peak, v);
    return 100.0 * (peak - step) / step;
  }
  int rise_cycles(double step) const {  // 10 % -> 90 %
    int t10 = -1, t90 = -1;
    for (int k = 0; k < static_cast<int>(trace.size()); ++k) {
      if (t10 < 0 && trace[k] >= 0.1 * step) t10 = k;
      if (t90 < 0 && trace[k] >= 0.9 * step) t90 = k;
    }
    return t90 < 0 ? -1 : t90 - t10;
  }
  int first_motion() const {
    for (int k = 0; k < static_cast<int>(trace.size()); ++k)
      if (trace[k] != 0.0) return k;
    return -1;
  }
  double final_error(double step) const { return trace.back() - step; }
};

void report(const char* what, const Loop& loop, double step) {
  std::printf(
      "%-58s overshoot %6.2f %%, rise (10-90 %%) %3d cycles, first motion at tick %d, "
      "final error %.2e deg\n",
      what, loop.overshoot_pct(step), loop.rise_cycles(step), loop.first_motion(), loop.final_error(step) / kDeg);
}

TEST_F(Compensators, DeadbeatReachesA1DegStepWithoutOvershootDespiteTheDelay) {
  const double step = 1.0 * kDeg;
  struct Case {
    const char* params;
    const char* label;
  } cases[] = {
      {"{max_step_deg: 0.1}", "deadbeat gain 1, max 0.1 deg/cycle"},
      {"{max_step_deg: 2}", "deadbeat gain 1, unsaturated"},
      {"{max_step_deg: 0.1, gain: 0.5}", "deadbeat gain 0.5, max 0.1 deg/cycle"},
      {"{max_step_deg: 0.1, max_accel_deg_per_s2: 100}", "deadbeat max 0.1 deg/cycle, 100 deg/s^2"},
      {"{max_step_deg: 0.1, prediction: internal}", "deadbeat internal prediction, max 0.1"},
  };
  for (const auto& cs : cases) {
    auto c = make("deadbeat", cs.params);
    Loop loop;
    loop.run(*c, Vec3(step, 0, 0), 300);
    report(cs.label, loop, step);
    EXPECT_LE(loop.overshoot_pct(step), 2.0) << cs.label;
    EXPECT_NEAR(loop.final_error(step), 0.0, 1e-6 * kDeg) << cs.label;
    EXPECT_GE(loop.rise_cycles(step), 0) << cs.label;
  }
  // unsaturated deadbeat: the pose jumps to the target one transport delay after the step
  auto c = make("deadbeat", "{max_step_deg: 2}");
  Loop loop;
  loop.run(*c, Vec3(step, 0, 0), 20);
  EXPECT_EQ(loop.first_motion(), 3);
  EXPECT_NEAR(loop.trace[3], step, 1e-15);
}

// fine_band_deg: the gain acts on the first band of the error, the excess is commanded whole: a
// 1 deg step goes at the step limit (0.5, then 0.5 - (1 - g) b), the rest decays by (1 - g).
TEST_F(Compensators, DeadbeatFineBandGoesAtTheLimitThenAveragesWithTheGain) {
  auto c = make("deadbeat", "{max_step_deg: 0.5, gain: 0.3, fine_band_deg: 0.05}");
  Loop loop;
  loop.run(*c, Vec3(kDeg, 0, 0), 80);
  report("deadbeat gain 0.3, fine band 0.05 deg, max 0.5 deg/cycle", loop, kDeg);
  EXPECT_EQ(loop.first_motion(), 3);
  EXPECT_NEAR(loop.trace[3], 0.5 * kDeg, 1e-12);
  EXPECT_NEAR(loop.trace[4], (1.0 - 0.7 * 0.05) * kDeg, 1e-12);
  EXPECT_NEAR(loop.trace[5], (1.0 - 0.7 * 0.05 * 0.7) * kDeg, 1e-12);  // inside the band: gain 0.3
  EXPECT_LE(loop.overshoot_pct(kDeg), 1e-9);
  EXPECT_NEAR(loop.final_error(kDeg), 0.0, 1e-9 * kDeg);
  // inside the band the gain alone acts (noise averaged as without the band)
  auto banded = make("deadbeat", "{max_step_deg: 0.5, gain: 0.3, fine_band_deg: 0.05}");
  auto plain = make("deadbeat", "{max_step_deg: 0.5, gain: 0.3}");
  Vec3 u1, u2;
  const Vec3 small(0.02 * kDeg, 0, 0);
  ASSERT_EQ(banded->compensate(input(small, small), u1), sdk::Result::ok);
  ASSERT_EQ(plain->compensate(input(small, small), u2), sdk::Result::ok);
  EXPECT_NEAR(u1.x(), 0.3 * 0.02 * kDeg, 1e-15);
  EXPECT_EQ(u1, u2);
}

TEST_F(Compensators, AccelerationLimitedDeadbeatRampsAndBrakes) {
  auto c = make("deadbeat", "{max_step_deg: 0.1, max_accel_deg_per_s2: 100}");
  Loop loop;
  loop.run(*c, Vec3(kDeg, 0, 0), 300);
  // increments are the pose differences (shifted by the delay): their change per cycle stays
  // within a = 100 deg/s^2 * dt^2, except the last braking cycle which may stop sooner
  const double a = 100 * kDeg * kDt * kDt;
  int violations = 0;
  for (std::size_t k = 2; k < loop.trace.size(); ++k) {
    const double du = (loop.trace[k] - loop.trace[k - 1]) - (loop.trace[k - 1] - loop.trace[k - 2]);
    if (du > a * (1 + 1e-9)) ++violations;  // never accelerates faster than allowed
  }
  EXPECT_EQ(violations, 0);
  EXPECT_LE(loop.overshoot_pct(kDeg), 0.0 + 1e-9);
}

TEST_F(Compensators, PaperHostCountingOnlyTheLastIncrementOvershootsWithUnityGain) {
  const double step = 1.0 * kDeg;
  auto unity = make("unity_saturation", "{max_step_deg: 0.1}");
  Loop paper;
  paper.accounted = 1;
  paper.run(*unity, Vec3(step, 0, 0), 300);
  report("unity_saturation, host counts 1 of 2 in flight (paper)", paper, step);
  EXPECT_GT(paper.overshoot_pct(step), 2.0);

  auto unity_full = make("unity_saturation", "{max_step_deg: 0.1}");
  Loop full;
  full.run(*unity_full, Vec3(step, 0, 0), 300);
  report("unity_saturation, host counts every increment in flight", full, step);
  EXPECT_LE(full.overshoot_pct(step), 2.0);

  // the internal (Smith) prediction does not depend on the host's counting
  auto smith = make("deadbeat", "{max_step_deg: 0.1, prediction: internal}");
  Loop robust;
  robust.accounted = 1;
  robust.run(*smith, Vec3(step, 0, 0), 300);
  report("deadbeat internal prediction, host counts 1 of 2 (paper)", robust, step);
  EXPECT_LE(robust.overshoot_pct(step), 2.0);
  EXPECT_NEAR(robust.final_error(step), 0.0, 1e-6 * kDeg);
}

TEST_F(Compensators, PiTracksARampWherePOnlyLags) {
  // Plane turning at a constant rate: the predicted error of a P law settles at rate*dt/kp;
  // the integral removes it.
  const double rate = 2.0 * kDeg;  // rad/s
  auto run = [&](const std::string& params) {
    auto c = make("pi", params);
    Vec3 pose = Vec3::Zero(), u;
    std::deque<Vec3> flight(2, Vec3::Zero());
    double predicted = 0;
    for (int k = 0; k < 3000; ++k) {
      const Vec3 target(rate * kDt * k, 0, 0);
      const Vec3 measured = target - pose;
      const Vec3 e = measured - flight[0] - flight[1];
      predicted = e.x();
      c->compensate(input(e, measured), u);
      flight.push_back(u);
      pose += flight.front();
      flight.pop_front();
    }
    return predicted;
  };
  EXPECT_NEAR(run("{max_step_deg: 1, kp: 0.5, ki: 0}"), rate * kDt / 0.5, 1e-9);
  EXPECT_NEAR(run("{max_step_deg: 1, kp: 0.5, ki: 1}"), 0.0, 1e-9);
}

}  // namespace
