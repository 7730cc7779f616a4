#pragma once
// Contract checks for world plugins (world.hpp), as plain functions (no GoogleTest).
//
// The world is driven as the core drives it: activate(), then advance() once per cycle with a
// robot state whose stamp and IPOC move on by one period and whose flange pose moves a little.
// What they check: activate() succeeds; advance() succeeds (ok, or stopped once the world has
// ended, and then stays stopped); if the world offers the service "sim_world" (it was created
// with `services`), its true flange pose is the FIST it was advanced from, its time never goes
// back, and a beam cast from the flange gives a distance that is NaN or >= 0; a state with a
// non-finite FIST is survived (no crash, and the next good state is taken); advance() allocates
// nothing (when a probe is given); deactivate / activate works.
#include <mint/sdk/services.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/sdk/world.hpp>
#include <mint/testkit/check.hpp>

#include <cmath>
#include <cstdint>

namespace mint::testkit {

struct WorldContractOptions {
  int cycles = 50;
  sdk::TimeNs period_ns = 12'000'000;
  sdk::Pose start_flange = sdk::Pose::Identity();  // the flange pose of the first state, in BASE
  AllocationProbe allocations{};
};

namespace detail {

// The state of cycle i: stamp i periods, IPOC i, the flange turned by i * 1e-4 rad about x.
inline sdk::RobotState world_test_state(const WorldContractOptions& opt, std::uint64_t i) {
  sdk::RobotState s;
  s.stamp_ns = static_cast<sdk::TimeNs>(i) * opt.period_ns;
  s.ipoc = i;
  s.fist = opt.start_flange * Eigen::AngleAxisd(1e-4 * static_cast<double>(i), sdk::Vec3::UnitX());
  s.fsoll = s.fist;
  s.valid = true;
  return s;
}

}  // namespace detail

inline CheckReport world_checks(sdk::World& world, const sdk::Services& services,
                                const WorldContractOptions& opt = {}) {
  using namespace mint::sdk;
  CheckReport report;
  const SimWorld* sim = services.find<SimWorld>();
  {
    Check c(report, "activate() succeeds");
    const Result r = world.activate();
    if (!c.expect(r == Result::ok, str("activate() returned ", to_string(r)))) return report;
  }
  std::uint64_t i = 0;
  bool ended = false;
  {
    Check c(report, "advance() succeeds every cycle (stopped once the world has ended, then for good)");
    for (; i < static_cast<std::uint64_t>(opt.cycles); ++i) {
      const Result r = world.advance(detail::world_test_state(opt, i));
      if (r == Result::stopped) {
        ended = true;
        continue;
      }
      if (!c.expect(!ended, str("advance() returned ", to_string(r), " at cycle ", i, " after it had ended")) ||
          !c.expect(r == Result::ok, str("advance() returned ", to_string(r), " at cycle ", i)))
        break;
    }
    if (ended) c.note("the world ended within the checked cycles");
  }
  {
    Check c(report, "the sim_world service follows the robot: FIST, time, beams");
    if (!sim) {
      c.not_checked("the world offers no \"sim_world\" service");
    } else {
      TimeNs last = sim->sim_time_ns();
      for (int k = 0; k < 5; ++k, ++i) {
        const RobotState s = detail::world_test_state(opt, i);
        (void)world.advance(s);
        const double off = (sim->true_flange_in_base().matrix() - s.fist.matrix()).cwiseAbs().maxCoeff();
        if (!c.expect(off < 1e-9, str("true_flange_in_base() is ", off, " away from the FIST advanced from"))) break;
        if (!c.expect(sim->sim_time_ns() >= last,
                      str("sim_time_ns() went back from ", last, " to ", sim->sim_time_ns())))
          break;
        last = sim->sim_time_ns();
        const double d = sim->cast_beam_mm(Beam{});
        if (!c.expect(std::isnan(d) || d >= 0.0, str("cast_beam_mm() along the flange's z gave ", d))) break;
      }
    }
  }
  {
    Check c(report, "a state with a non-finite FIST is survived");
    RobotState bad = detail::world_test_state(opt, i++);
    bad.fist.translation() = Vec3(kNaN, 0.0, 0.0);
    bad.valid = false;
    (void)world.advance(bad);
    const RobotState good = detail::world_test_state(opt, i++);
    const Result r = world.advance(good);
    c.expect(r == Result::ok || r == Result::stopped, str("advance() after it returned ", to_string(r)));
    if (sim) {
      const double off = (sim->true_flange_in_base().matrix() - good.fist.matrix()).cwiseAbs().maxCoeff();
      c.expect(off < 1e-9, str("after a bad state the world did not take the next good FIST (", off, " away)"));
    }
  }
  {
    Check c(report, "advance() does not allocate");
    if (!opt.allocations.enabled()) {
      c.not_checked(kNoAllocationCounter);
    } else {
      opt.allocations.start();
      for (int k = 0; k < opt.cycles; ++k, ++i) (void)world.advance(detail::world_test_state(opt, i));
      const std::uint64_t n = opt.allocations.stop();
      c.expect(n == 0, str("advance() allocated ", n, " times in ", opt.cycles, " cycles"));
    }
  }
  {
    Check c(report, "survives deactivate / activate");
    c.expect(world.deactivate() == Result::ok, "deactivate() failed");
    c.expect(world.activate() == Result::ok, "activate() again failed");
    const Result r = world.advance(detail::world_test_state(opt, i++));
    c.expect(r == Result::ok || r == Result::stopped, str("advance() after activate returned ", to_string(r)));
    c.expect(world.deactivate() == Result::ok, "deactivate() at the end failed");
  }
  return report;
}

}  // namespace mint::testkit
