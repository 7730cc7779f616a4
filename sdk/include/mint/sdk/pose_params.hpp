#pragma once
// A pose as configurations write it: `{ xyz_mm: [x, y, z], abc_deg: [a, b, c] }`, KUKA A, B, C in
// degrees (docs/conventions.md); `abc_deg` may be left out (0, 0, 0). Every problem is a
// ConfigError located at the key. One reader for the robot's start pose, a module's mount and
// sensor poses, and a world's plane and report frames.
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/params.hpp>

#include <array>

namespace mint::sdk {

inline Pose pose_from_params(const Params& p) {
  p.reject_unknown_keys({"xyz_mm", "abc_deg"});
  const auto xyz = p.numbers<3>("xyz_mm");
  std::array<double, 3> abc{0, 0, 0};
  if (p.has("abc_deg")) abc = p.numbers<3>("abc_deg");
  return pose_from_kuka({xyz[0], xyz[1], xyz[2], abc[0], abc[1], abc[2]});
}

}  // namespace mint::sdk
