#pragma once
// The surface models of the surface_fit estimator, fitted to N spots in the module frame S, each
// giving the point where the tool axis (the line through the drilling point D = (Dx, Dy) along S's
// z) meets the fitted surface, and the surface's normal there (docs/estimators.md).
//
//   plane     z = a + b u + c w                            (u, w = x - Dx, y - Dy; 3 spots)
//   quadric   z = a + b u + c w + d u^2 + e u w + f w^2     (6 spots): any smooth skin to 2nd order
//   sphere    (P - Q).n - k/2 |P - Q|^2 = 0                 (3 spots with k = +-1/R known, else 4)
//   cylinder  (P - Q).n - k/2 |(P - Q) across a|^2 = 0      (axis a: the configured direction made
//             perpendicular to n; 3 spots with k known, else 4)
// where Q = (Dx, Dy, h) is the surface point on the tool axis and n = Ry(ty) Rx(tx) e_z the normal
// there (the tilt convention of plane_math/tilt.hpp). k > 0: convex (the skin falls away from
// the tool). The implicit forms are exact (their zero set is the sphere, the cylinder) and smooth
// through k = 0 (a plane), so an unknown curvature can be fitted from a plane's start.
//
// Linear models: weighted least squares by the eigen-decomposition of the normal equations in
// scaled coordinates; a direction they do not determine is left out (pseudo-inverse) only when
// neither the normal nor the height at D depends on it, otherwise the fit is degenerate (six
// spots on one circle, say: the skin's mean curvature does not show in them). Sphere and cylinder:
// Gauss-Newton from the linear plane's (curvature-corrected) start. No allocation.
#include <mint/sdk/types.hpp>

#include <array>
#include <span>

namespace mint::surface_fit {

enum class Model { plane, quadric, sphere, cylinder };

struct ModelSpec {
  Model model = Model::plane;
  bool curvature_known = false;
  double curvature_per_mm = 0.0;        // with curvature_known: +1/R convex, -1/R concave
  sdk::Vec3 axis = sdk::Vec3::UnitY();  // cylinder: the axis direction in S (unit)
};

// How many spots the model needs (its unknowns).
std::size_t spots_needed(const ModelSpec& m);

struct SurfaceFit {
  bool ok = false;
  sdk::Vec3 point_mm = sdk::Vec3::Zero();  // Q: where the tool axis meets the fitted surface
  sdk::Vec3 normal = sdk::Vec3::UnitZ();   // unit, into the part (n.z > 0)
  double rms_residual_mm = sdk::kNaN;
  double curvature_per_mm = sdk::kNaN;  // sphere / cylinder: the fitted (or given) k
  // First-order standard deviation of the tilt (rad) from the spots' height noise; NaN without it.
  double tilt_rx_std_rad = sdk::kNaN, tilt_ry_std_rad = sdk::kNaN;
  const char* why = "";  // when !ok: a static reason
};

// spots: in S; height_std_mm: per spot, the standard deviation of its position along the beam
// projected on z (empty: equal weights, no deviation reported). drill: D (x, y).
SurfaceFit fit_surface(const ModelSpec& m, std::span<const sdk::Vec3> spots, std::span<const double> height_std_mm,
                       const sdk::Vec3& drill) noexcept;

// For set_geometry: with spots at these (x, y) (their z left at 0), is the normal at D
// determined by the model? False with a reason (e.g. six spots on one circle for the quadric).
bool normal_determined(const ModelSpec& m, std::span<const sdk::Vec3> spots, const sdk::Vec3& drill,
                       const char** why) noexcept;

}  // namespace mint::surface_fit
