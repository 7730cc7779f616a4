#pragma once
// Closed-form geometry of the simulated robot: the servo's approach. (The increment limit is
// the one clipping rule of mint/sdk/step_limit.hpp; the beam cast against the plane is the
// world's: plugins/worlds/sim_plane/beam_cast.hpp.)
#include <mint/sdk/types.hpp>

namespace mint::sim {

// Moves `from` a fraction alpha of the way to `to`: position linearly, rotation by slerp.
inline sdk::Pose approach(const sdk::Pose& from, const sdk::Pose& to, double alpha) noexcept {
  sdk::Pose p = sdk::Pose::Identity();
  p.translation() = from.translation() + alpha * (to.translation() - from.translation());
  const Eigen::Quaterniond qa(from.linear()), qb(to.linear());
  p.linear() = qa.slerp(alpha, qb).toRotationMatrix();
  return p;
}

}  // namespace mint::sim
