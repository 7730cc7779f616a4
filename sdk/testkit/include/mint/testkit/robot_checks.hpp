#pragma once
// Contract checks for robot-interface plugins, as plain functions (no GoogleTest). The robot
// must be able to run without a controller on the other end (a simulator, or a transport
// plugin pointed at a loopback test peer that answers).
//
// What they check: limits() are sane (step limits > 0 and finite, delay >= 0); activate()
// succeeds; every receive() succeeds with a valid state whose FIST and FSOLL are finite rigid
// transforms, and IPOC never goes back; send(zero) succeeds; a NaN increment is refused (a
// failed Result); receive()/send() allocate nothing (when a probe is given); deactivate/activate
// works; stop() succeeds and afterwards no increment is accepted. The robot is stopped when the
// checks return.
#include <mint/sdk/robot.hpp>
#include <mint/testkit/check.hpp>

#include <cmath>
#include <cstdint>

namespace mint::testkit {

struct RobotContractOptions {
  int cycles = 50;
  sdk::TimeNs timeout_ns = 100'000'000;  // receive() timeout (robot-paced interfaces)
  AllocationProbe allocations{};
};

namespace detail {

inline bool is_rigid_transform(const sdk::Pose& p) {
  if (!p.matrix().allFinite()) return false;
  const sdk::Mat3 r = p.linear();
  return (r.transpose() * r - sdk::Mat3::Identity()).cwiseAbs().maxCoeff() < 1e-6 && r.determinant() > 0.0;
}

inline bool state_well_formed(Check& c, sdk::Result r, const sdk::RobotState& s) {
  bool ok = c.expect(sdk::succeeded(r), str("receive() returned ", sdk::to_string(r)));
  ok = c.expect(s.valid, "a successful receive() gives a valid state") && ok;
  ok = c.expect(is_rigid_transform(s.fist), "FIST must be a finite rigid transform") && ok;
  return c.expect(is_rigid_transform(s.fsoll), "FSOLL must be a finite rigid transform") && ok;
}

}  // namespace detail

inline CheckReport robot_checks(sdk::RobotInterface& robot, const RobotContractOptions& opt = {}) {
  using namespace mint::sdk;
  CheckReport report;
  {
    Check c(report, "limits() are sane");
    const RobotLimits l = robot.limits();
    c.expect(std::isfinite(l.max_step_rotation_rad) && l.max_step_rotation_rad > 0.0,
             str("max_step_rotation_rad ", l.max_step_rotation_rad));
    c.expect(std::isfinite(l.max_step_translation_mm) && l.max_step_translation_mm > 0.0,
             str("max_step_translation_mm ", l.max_step_translation_mm));
    c.expect(l.transport_delay_cycles >= 0, str("transport_delay_cycles ", l.transport_delay_cycles));
    c.note(str("declared: at most ", l.max_step_rotation_rad * 180.0 / 3.14159265358979323846, " deg and ",
               l.max_step_translation_mm, " mm a cycle, transport delay ", l.transport_delay_cycles, " cycles"));
  }
  {
    Check c(report, "activate() succeeds");
    const Result r = robot.activate();
    if (!c.expect(r == Result::ok, str("activate() returned ", to_string(r)))) return report;
  }
  RobotState s;
  {
    Check c(report, "receive() gives valid rigid poses, IPOC never goes back, send(zero) succeeds");
    std::uint64_t last_ipoc = 0;
    for (int i = 0; i < opt.cycles; ++i) {
      const Result r = robot.receive(opt.timeout_ns, s);
      if (!detail::state_well_formed(c, r, s)) break;
      if (i > 0 && !c.expect(s.ipoc >= last_ipoc, str("IPOC went back from ", last_ipoc, " to ", s.ipoc))) break;
      last_ipoc = s.ipoc;
      const Result w = robot.send(Correction::zero());
      if (!c.expect(w == Result::ok, str("send(zero) returned ", to_string(w)))) break;
    }
  }
  {
    Check c(report, "a NaN increment is refused and the robot keeps working");
    Correction bad;
    bad.delta.translation() = Vec3(kNaN, 0.0, 0.0);
    c.expect(failed(robot.send(bad)), "a NaN increment was accepted");
    for (int i = 0; i < 8; ++i) {
      if (!detail::state_well_formed(c, robot.receive(opt.timeout_ns, s), s)) break;
      if (!c.expect(robot.send(Correction::zero()) == Result::ok, "send(zero) failed after the NaN")) break;
    }
  }
  {
    Check c(report, "receive() and send() do not allocate");
    if (!opt.allocations.enabled()) {
      c.not_checked(kNoAllocationCounter);
    } else {
      Correction small;
      small.delta = Eigen::AngleAxisd(1e-5, Vec3::UnitX()) * Pose::Identity();
      opt.allocations.start();
      for (int i = 0; i < opt.cycles; ++i) {
        (void)robot.receive(opt.timeout_ns, s);
        (void)robot.send(small);
      }
      const std::uint64_t n = opt.allocations.stop();
      c.expect(n == 0, str("the cycle calls allocated ", n, " times in ", opt.cycles, " cycles"));
    }
  }
  {
    Check c(report, "survives deactivate / activate");
    c.expect(robot.deactivate() == Result::ok, "deactivate() failed");
    c.expect(robot.activate() == Result::ok, "activate() again failed");
    if (detail::state_well_formed(c, robot.receive(opt.timeout_ns, s), s))
      c.expect(robot.send(Correction::zero()) == Result::ok, "send(zero) failed after activate");
  }
  {
    Check c(report, "after stop() no increment is accepted");
    const Result r = robot.stop();
    c.expect(succeeded(r), str("stop() returned ", to_string(r)));
    (void)robot.receive(opt.timeout_ns, s);
    Correction move;
    move.delta = Eigen::AngleAxisd(1e-4, Vec3::UnitY()) * Pose::Identity();
    c.expect(robot.send(move) != Result::ok, "send() accepted an increment after stop()");
  }
  return report;
}

}  // namespace mint::testkit
