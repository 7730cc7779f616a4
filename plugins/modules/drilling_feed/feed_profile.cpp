#include "feed_profile.hpp"

#include <algorithm>
#include <cmath>

namespace mint::drilling_feed {

double FeedProfile::step_toward(double goal_mm, const FeedLimits& lim, double dt) noexcept {
  const double remaining = goal_mm - position_mm_;
  const double dv = lim.accel_mm_s2 * dt;
  // Close enough to arrive within one period at the current speed, or within one speed step:
  // take the rest and be at rest there.
  if (std::abs(remaining) <= std::max(std::abs(speed_mm_s_) * dt, dv * dt)) {
    position_mm_ = goal_mm;
    speed_mm_s_ = 0.0;
    return remaining;
  }
  const double dir = remaining > 0 ? 1.0 : -1.0;
  // The fastest speed from which we can still stop at the goal: v^2 = 2 a d, taken on the
  // distance left after this step so the discrete braking never overshoots.
  const double stoppable =
      std::sqrt(std::max(0.0, 2.0 * lim.accel_mm_s2 * (std::abs(remaining) - std::abs(speed_mm_s_) * dt)));
  const double target = dir * std::min(lim.speed_mm_s, stoppable);
  speed_mm_s_ += std::clamp(target - speed_mm_s_, -dv, dv);
  double step = speed_mm_s_ * dt;
  if (std::abs(step) > std::abs(remaining)) step = remaining;
  position_mm_ += step;
  return step;
}

double FeedProfile::brake(const FeedLimits& lim, double dt) noexcept {
  const double dv = lim.accel_mm_s2 * dt;
  if (std::abs(speed_mm_s_) <= dv) speed_mm_s_ = 0.0;
  else speed_mm_s_ -= speed_mm_s_ > 0 ? dv : -dv;
  const double step = speed_mm_s_ * dt;
  position_mm_ += step;
  return step;
}

}  // namespace mint::drilling_feed
