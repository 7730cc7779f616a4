#pragma once
// The simulated world, offered by a world plugin (world.hpp; plugins/worlds/sim_plane) as the
// service "sim_world": the robot's true flange pose and a target surface, as of the cycle's
// advance(). Sensors with `source: sim` cast their beams into it.
#include <mint/sdk/services.hpp>
#include <mint/sdk/types.hpp>

#include <cmath>

namespace mint::sdk {

class SimWorld : public Service {
 public:
  static constexpr const char* kServiceName = "sim_world";

  // True distance along a beam given in the flange frame, at the current simulated time, to the
  // target surface; NaN when the beam misses it or points away from it.
  virtual double cast_beam_mm(const Beam& beam_in_flange) const noexcept = 0;
  virtual Pose true_flange_in_base() const noexcept = 0;
  virtual Pose plane_in_base() const noexcept = 0;  // plane frame: z = surface normal
  virtual TimeNs sim_time_ns() const noexcept = 0;
  // The unit surface normal in BASE, into the part, where a beam given in the flange frame meets
  // the target; NaN when it misses. A plane's is its z everywhere (the default); a curved
  // world overrides it (the world contract checks it against finite differences of beam casts).
  virtual Vec3 normal_at_beam(const Beam& beam_in_flange) const noexcept {
    (void)beam_in_flange;
    return plane_in_base().linear().col(2);
  }
  // The distance along a beam given in the target's own frame (its origin on the skin, z the
  // normal there, into the part), whatever the flange's pose; NaN when it misses. For set-up
  // checks such as a layout's principle (curvature) error, never for the loop. A plane's: z = 0.
  virtual double cast_in_target_mm(const Beam& beam_in_target) const noexcept {
    const Vec3 d = beam_in_target.direction.normalized();
    if (!(beam_in_target.origin_mm.z() <= 0.0) || !(std::abs(d.z()) >= 1e-9)) return kNaN;
    const double s = -beam_in_target.origin_mm.z() / d.z();
    return s >= 0.0 ? s : kNaN;
  }
};

}  // namespace mint::sdk
