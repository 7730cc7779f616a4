#pragma once
// The one step limiter: how an increment that is too large for one cycle is clipped. The core
// (its `limits:` block, core/src/limits.cpp), sim_kuka and kuka_rsi (their controller's own
// per-cycle limit) all call these functions, so the simulated robot clips exactly as the real
// driver and as the core do. The rule is written down once, in docs/architecture.md ("One
// clipping rule"):
//
//   An increment T = [R, t] (flange frame; R a rotation by the angle theta about the axis u,
//   t in mm) is
//   - refused (replaced by the identity) unless it is finite and R is a rotation: every entry
//     of R^T R - I within 1e-6 and |det R - 1| <= 1e-6 (is_rigid);
//   - within its limit when theta <= max_rotation_rad and |t| <= max_translation_mm (both
//     times 1 + tolerance: 0 in the core, 1e-9 in a robot behind it, see StepLimit);
//   - otherwise scaled as a whole by f = min(max_rotation_rad / theta, max_translation_mm / |t|):
//     R' = Rot(u, f theta), t' = f t. The same factor for both keeps the direction of motion, and
//     a rotation about a point p (t = (I - R) p) stays a rotation about p to first order: p moves
//     by f (1 - f) theta^2 |p_perp| / 2 to second order (p_perp: p's part normal to u).
//
// The step-change (rate) limit applies the same idea to the change between two consecutive
// increments: rotation vectors and translations are moved from the previous increment toward
// the requested one by the largest fraction g in [0, 1] that keeps both changes within their
// limits.
//
// A compensator's `max_step_deg` is not this: it is the saturation of the paper's control law
// (part of the law, in the law's tilt coordinates), not a safety limit on what is sent.
#include <mint/sdk/types.hpp>

#include <cstdint>

namespace mint::sdk {

// A per-cycle limit on an increment (or on the change of an increment from the last one).
struct StepLimit {
  double max_rotation_rad = 0.0;
  double max_translation_mm = 0.0;
  // Relative: within when theta <= max_rotation_rad (1 + tolerance), and the same for |t|. The
  // core clips first, exactly (0). A robot behind it uses kDownstreamTolerance: what the core
  // clipped onto the same limit lands on it only to round-off, and is not clipped (nor counted)
  // a second time.
  double tolerance = 0.0;
};

inline constexpr double kDownstreamTolerance = 1e-9;

enum class StepOutcome : std::uint8_t { within, scaled, refused };

// Finite, and the rotation part a rotation: every entry of R^T R - I within 1e-6 and
// |det R - 1| <= 1e-6.
bool is_rigid(const Pose& p) noexcept;

// The rule's factor for an increment of rotation angle `angle_rad` and translation length
// `length_mm`: 1 when within the limit, else min(max_rotation / angle, max_translation / length).
double step_scale(double angle_rad, double length_mm, const StepLimit& limit) noexcept;

// Applies the rule to `increment` in place: unchanged (within), scaled, or set to the identity
// (refused: not finite or not rigid).
StepOutcome limit_step(Pose& increment, const StepLimit& limit) noexcept;

// The rate limit: moves `increment` from `previous` toward itself by the largest fraction that
// keeps the change of the rotation vector and of the translation within `change` (rotation
// vectors and translations blended linearly). True when it changed the increment. Both poses
// must be rigid (call limit_step first).
bool limit_step_change(Pose& increment, const Pose& previous, const StepLimit& change) noexcept;

// The rotation vector (axis times angle, rad) of a rotation and back.
Vec3 rotation_vector(const Mat3& R) noexcept;
Mat3 rotation_from_vector(const Vec3& w) noexcept;

}  // namespace mint::sdk
