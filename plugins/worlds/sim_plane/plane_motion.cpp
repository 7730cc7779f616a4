#include "plane_motion.hpp"

#include <mint/sdk/geometry.hpp>

#include <random>

namespace mint::sim {

PlaneMotion::PlaneMotion(const sdk::Pose& origin_in_base, std::optional<PlanePattern> pattern,
                         double actuation_noise_rad, std::uint64_t seed)
    : origin_(origin_in_base), pattern_(std::move(pattern)) {
  if (!pattern_) return;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> error(-actuation_noise_rad, actuation_noise_rad);
  for (const PatternSegment& s : pattern_->segments()) {
    sdk::Mat3 e = sdk::Mat3::Identity();
    if (actuation_noise_rad > 0.0) {
      const double da = error(rng), db = error(rng), dc = error(rng);
      e = sdk::rotation_from_abc_rad(da, db, dc);
    }
    errors_.push_back(e);
    actual_.push_back(sdk::rotation_from_abc_rad(s.abc_rad.x(), s.abc_rad.y(), s.abc_rad.z()) * e);
  }
}

sdk::Mat3 PlaneMotion::commanded_relative_at(sdk::TimeNs t) const noexcept {
  return pattern_ ? pattern_->rotation_at(t) : sdk::Mat3::Identity();
}

sdk::Pose PlaneMotion::pose_at(sdk::TimeNs t) const noexcept {
  if (!pattern_) return origin_;
  const PatternPhase ph = pattern_->phase_at(t);
  const sdk::Mat3 rel =
      ph.from == ph.to ? actual_[ph.to] : slerp_rotation(actual_[ph.from], actual_[ph.to], ph.fraction);
  sdk::Pose p = origin_;
  p.linear() = origin_.linear() * rel;
  return p;
}

}  // namespace mint::sim
