#pragma once
// The target-plane pattern file (docs/architecture.md, "Target-plane pattern files"):
//
//   pattern: 1
//   hold_s: 5.0          # default hold of each segment
//   transition_s: 0.0    # default time to move into a segment from the previous one (0 = a step)
//   segments:            # orientation relative to the plane's origin pose, KUKA A, B, C in deg
//     - { abc_deg: [0, 0, 0] }
//     - { abc_deg: [0, 1, 0], hold_s: 5.0, transition_s: 0.5 }
//
// Timeline: segment 0 is held from t = 0 for its hold_s; every later segment i is first reached
// by a transition of its transition_s (from segment i-1), then held for its hold_s. The
// orientation during a transition is the slerp of the two segment rotations, linear in time.
#include <mint/sdk/params.hpp>
#include <mint/sdk/types.hpp>

#include <string>
#include <vector>

namespace mint::sim {

struct PatternSegment {
  sdk::Vec3 abc_rad = sdk::Vec3::Zero();  // KUKA A, B, C relative to the plane's origin pose
  sdk::TimeNs transition_ns = 0;          // time to move into this segment (ignored for the first)
  sdk::TimeNs hold_ns = 0;
  std::string label;
};

// Where the pattern is at a time: moving from segment `from` to `to` (from == to while holding),
// `fraction` of the way (1 while holding).
struct PatternPhase {
  std::size_t from = 0;
  std::size_t to = 0;
  double fraction = 1.0;
  bool ended = false;  // t is at or after the end of the pattern (the last segment is held)
};

class PlanePattern {
 public:
  // Reads and checks a pattern file; every problem is a ConfigError located in that file.
  static PlanePattern load(const std::string& path);
  static PlanePattern from_params(const sdk::Params& doc);

  const std::vector<PatternSegment>& segments() const noexcept { return segments_; }
  sdk::TimeNs duration_ns() const noexcept { return ends_.empty() ? 0 : ends_.back(); }
  // Start of segment i's hold (its transition ends here).
  sdk::TimeNs hold_start_ns(std::size_t i) const { return hold_starts_.at(i); }

  PatternPhase phase_at(sdk::TimeNs t_ns) const noexcept;  // a pure function of t
  // The commanded relative rotation R(abc) at t, noise-free.
  sdk::Mat3 rotation_at(sdk::TimeNs t_ns) const noexcept;

 private:
  std::vector<PatternSegment> segments_;
  std::vector<sdk::TimeNs> hold_starts_;  // per segment
  std::vector<sdk::TimeNs> ends_;         // per segment: end of its hold
};

// Slerp between two rotations, u in [0, 1].
sdk::Mat3 slerp_rotation(const sdk::Mat3& a, const sdk::Mat3& b, double u);

}  // namespace mint::sim
