#pragma once
// The principle (curvature) error of a layout: what its estimator reads on a curved skin while
// the tool stands exactly square to it at the drilling point, with perfect sensors. On a plane it
// is zero; on a cylinder of radius R the paper's L layout with the drilling point at S1 reads
// atan(L1 / 2R). Used by the module's set-up check against a simulated part and by `mint budget`.
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/types.hpp>

#include <functional>
#include <string>
#include <vector>

namespace mint::perpendicularity {

// The distance along a beam given in the skin's own frame (origin on the skin, z the normal there,
// into the part); NaN when it misses.
using SkinCaster = std::function<double(const sdk::Beam& beam_in_skin)>;

struct PrincipleError {
  bool ok = false;
  double rx_rad = sdk::kNaN, ry_rad = sdk::kNaN;
  std::string why;  // when !ok
  double angle_rad() const;
};

// The skin's frame is the module frame moved to the point where the tool axis through `drill`
// meets the skin, `standoff_mm` along S's z, axes kept (the tool square). `est` has its geometry
// (and drilling point) set.
PrincipleError principle_error(sdk::Estimator& est, const std::vector<sdk::Beam>& beams_in_module,
                               const sdk::Vec3& drill, double standoff_mm, const SkinCaster& cast);

// Closed-form skins for the budget's --radius: a convex cylinder along S's x or y, or a sphere.
enum class SkinKind { cylinder_x, cylinder_y, sphere };
SkinCaster closed_form_skin(SkinKind kind, double radius_mm);
const char* to_string(SkinKind kind);

}  // namespace mint::perpendicularity
