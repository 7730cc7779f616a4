#pragma once
// Contract checks for world plugins (world.hpp), as plain functions (no GoogleTest).
//
// The world is driven as the core drives it: activate(), then advance() once per cycle with a
// robot state whose stamp and IPOC move on by one period and whose flange pose moves a little.
// What they check: activate() succeeds; advance() succeeds (ok, or stopped once the world has
// ended, and then stays stopped); if the world offers the service "sim_world" (it was created
// with `services`), its true flange pose is the FIST it was advanced from, its time never goes
// back, a beam cast from the flange gives a distance that is NaN or >= 0, and the surface normal
// there (normal_at_beam) is the one the beam casts give by finite differences; a state with a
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
  // How far normal_at_beam() may be from the beams' finite differences: exact surfaces 2e-6 rad;
  // a mesh whose normals are interpolated across flat facets needs about its facet angle.
  double normal_tolerance_rad = 2e-6;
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
    Check c(report, "the surface normal is that of the beam casts (finite differences about the flange's z)");
    if (!sim) {
      c.not_checked("the world offers no \"sim_world\" service");
    } else {
      // Four beams parallel to the flange's z, +-h across x and y: the cross product of the two
      // chords between their spots is the normal to second order in h.
      constexpr double h = 0.05;
      const double d0 = sim->cast_beam_mm(Beam{});
      const Vec3 n = sim->normal_at_beam(Beam{});
      if (!std::isfinite(d0)) {
        c.not_checked("the flange's z misses the target at the checked pose");
      } else if (c.expect(n.allFinite() && std::abs(n.norm() - 1.0) < 1e-9,
                          str("normal_at_beam() is not a unit vector: (", n.x(), ", ", n.y(), ", ", n.z(), ")"))) {
        const Pose& F = sim->true_flange_in_base();
        auto spot = [&](double x, double y) {
          const Beam b{Vec3(x, y, 0.0), Vec3::UnitZ()};
          return Vec3(F * b.point_at(sim->cast_beam_mm(b)));
        };
        const Vec3 fd = (spot(h, 0) - spot(-h, 0)).cross(spot(0, h) - spot(0, -h)).normalized();
        const Vec3 along = F.linear().col(2);
        const Vec3 fd_in = fd.dot(along) < 0.0 ? Vec3(-fd) : fd;  // into the part: along the beams
        const double angle = std::atan2(fd_in.cross(n).norm(), fd_in.dot(n));
        c.expect(angle < opt.normal_tolerance_rad,
                 str("normal_at_beam() is ", angle, " rad from the beams' finite differences"));
        c.expect(n.dot(along) > 0.0, "normal_at_beam() does not point into the part (along the beam)");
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
