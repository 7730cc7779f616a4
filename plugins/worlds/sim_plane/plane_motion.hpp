#pragma once
// The target plane's pose in BASE as a pure function of time: the origin pose, turned by the
// pattern's relative orientation, with the positioning error of the robot that carries it.
//
//   B_R_plane(t) = B_R_origin * R_pattern(t)      (the pattern's ABC act in the origin's frame)
//
// Positioning error (the KR500's +-0.05 deg): drawn once per segment, uniform in
// [-a, a] on each of A, B, C, as R_seg * R(dA, dB, dC); the plane holds that pose while it
// holds the segment, and a transition slerps between the two erroneous poses. Drawn at
// construction from the seed, so the pose at t does not depend on the order of queries.
#include "plane_pattern.hpp"

#include <mint/sdk/types.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace mint::sim {

class PlaneMotion {
 public:
  // Without a pattern the plane stays at its origin pose, exactly (a fixed part, no robot).
  PlaneMotion(const sdk::Pose& origin_in_base, std::optional<PlanePattern> pattern, double actuation_noise_rad,
              std::uint64_t seed);

  sdk::Pose pose_at(sdk::TimeNs t_ns) const noexcept;
  const sdk::Pose& origin() const noexcept { return origin_; }
  const std::optional<PlanePattern>& pattern() const noexcept { return pattern_; }
  // The relative rotation the pattern commands at t (noise-free), identity without a pattern.
  sdk::Mat3 commanded_relative_at(sdk::TimeNs t_ns) const noexcept;
  // The positioning error drawn for segment i.
  const sdk::Mat3& segment_error(std::size_t i) const { return errors_.at(i); }

 private:
  sdk::Pose origin_;
  std::optional<PlanePattern> pattern_;
  std::vector<sdk::Mat3> actual_;  // per segment: R_seg * R_error
  std::vector<sdk::Mat3> errors_;
};

}  // namespace mint::sim
