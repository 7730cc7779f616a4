#pragma once
// Estimator kind: from the beams' geometry and one distance per beam, the surface in the module
// frame S (docs/conventions.md: Eq. 1 tangent, Eq. 4-6 vectorial, least-squares plane fit; and
// docs/estimators.md: surface_fit, the normal at the drilling point of a curved skin).
#include <span>

#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

#include <cmath>

namespace mint::sdk {

class Estimator : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::estimator;

  // The beams in the module frame, in sensor order (S1 first: its spot is the plane origin).
  // Returns degenerate/invalid_input if the layout cannot be used by this estimator; `why` gets
  // a readable reason (may be null).
  Result set_geometry(std::span<const Beam> beams_in_module, std::string* why = nullptr) noexcept {
    try {
      return on_set_geometry(beams_in_module, why);
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  // The drilling point: where the tool axis (S's z) crosses the sensors' plane z = 0, in S
  // (point_mm.z() is ignored). Once, before set_geometry (so that a layout check there can use it;
  // the perpendicularity module does so) or after it. From then on every estimate's origin is
  // the point where the tool axis meets the estimated surface, and its normal the normal there.
  // Without this call the origin stays the spot of S1 (the paper's behaviour, bit for bit).
  // An estimator that models a plane needs to do nothing: the normal is the same everywhere, and
  // estimate() moves the origin along the tool axis onto the plane. One that models a curved
  // surface overrides on_set_drill_point(), computes the normal at that point and sets
  // reports_at_drill_point_.
  Result set_drill_point(const Vec3& point_mm, std::string* why = nullptr) noexcept {
    try {
      if (!std::isfinite(point_mm.x()) || !std::isfinite(point_mm.y())) return Result::invalid_input;
      drill_point_mm_ = Vec3(point_mm.x(), point_mm.y(), 0.0);
      has_drill_point_ = true;
      const Result r = on_set_drill_point(drill_point_mm_, why);
      if (failed(r)) has_drill_point_ = false;
      return r;
    } catch (...) {
      has_drill_point_ = false;
      return Result::plugin_threw;
    }
  }
  // One standard deviation of each beam's distance, in sensor order (the sensors' repeatability),
  // so an estimator can report theta_rx_std_rad / theta_ry_std_rad. Once, after set_geometry;
  // an estimator that does not compute them ignores it.
  Result set_noise(std::span<const double> distance_std_mm) noexcept {
    try {
      return on_set_noise(distance_std_mm);
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  // One distance per beam; all must be finite. Never allocates.
  Result estimate(std::span<const double> distances_mm, PlaneEstimate& out) noexcept {
    try {
      const Result r = on_estimate(distances_mm, out);
      if (succeeded(r) && out.valid && has_drill_point_ && !reports_at_drill_point_) move_origin_onto_tool_axis(out);
      return r;
    } catch (...) {
      out.valid = false;
      return Result::plugin_threw;
    }
  }
  bool has_drill_point() const noexcept { return has_drill_point_; }
  const Vec3& drill_point_mm() const noexcept { return drill_point_mm_; }

 protected:
  virtual Result on_set_geometry(std::span<const Beam> beams_in_module, std::string* why) = 0;
  virtual Result on_estimate(std::span<const double> distances_mm, PlaneEstimate& out) = 0;
  virtual Result on_set_drill_point(const Vec3& /*point_mm*/, std::string* /*why*/) { return Result::ok; }
  virtual Result on_set_noise(std::span<const double> /*distance_std_mm*/) { return Result::ok; }

  // Set by an estimator whose estimate() already reports the origin and normal at the drilling
  // point (a curved-surface model); then estimate() leaves its origin alone.
  bool reports_at_drill_point_ = false;

 private:
  // The plane through out.origin_mm with normal out.normal, met by the line through the drilling
  // point along S's z. A plane (nearly) parallel to the tool axis is no estimate.
  void move_origin_onto_tool_axis(PlaneEstimate& out) const noexcept {
    const double nz = out.normal.z();
    if (!(std::abs(nz) > 1e-9)) {
      out.valid = false;
      return;
    }
    const double z = out.origin_mm.z() + (out.normal.x() * (out.origin_mm.x() - drill_point_mm_.x()) +
                                          out.normal.y() * (out.origin_mm.y() - drill_point_mm_.y())) /
                                             nz;
    out.origin_mm = Vec3(drill_point_mm_.x(), drill_point_mm_.y(), z);
  }

  Vec3 drill_point_mm_ = Vec3::Zero();
  bool has_drill_point_ = false;
};

}  // namespace mint::sdk
