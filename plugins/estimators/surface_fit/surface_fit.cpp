// surface_fit: the normal at the drilling point of a curved skin. Least squares over N spots of
// a plane, a quadric (any smooth skin, 6 spots), or a sphere or cylinder (3 spots with the part's
// radius known, 4 without). Reports the point where the tool axis meets the fitted surface, the
// normal there, the RMS residual and the tilt's standard deviation from the sensors' noise.
#include "surface_models.hpp"

#include <mint/plane_math/beams.hpp>
#include <mint/plane_math/estimate.hpp>
#include <mint/plane_math/plane_frame.hpp>
#include <mint/plane_math/spots.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>

#include <array>
#include <cmath>
#include <string>

namespace {

using namespace mint;
namespace pm = mint::plane_math;
namespace sf = mint::surface_fit;

sf::ModelSpec read_model(const sdk::Params& p) {
  sf::ModelSpec m;
  constexpr sf::Model kModels[] = {sf::Model::plane, sf::Model::quadric, sf::Model::sphere, sf::Model::cylinder};
  m.model = kModels[p.choice("model", {"plane", "quadric", "sphere", "cylinder"})];
  const bool curved = m.model == sf::Model::sphere || m.model == sf::Model::cylinder;
  if (p.has("radius_mm")) {
    if (!curved) p.fail("radius_mm", "only the sphere and cylinder models take the part's radius");
    const double r = p.number("radius_mm");
    if (!(r > 0.0) || !std::isfinite(r)) p.fail("radius_mm", "expected a radius > 0 mm, got " + std::to_string(r));
    m.curvature_known = true;
    m.curvature_per_mm = (p.boolean("convex") ? 1.0 : -1.0) / r;
  } else if (p.has("convex")) {
    p.fail("convex", "convex gives the sign of a known radius: add radius_mm, or remove convex");
  }
  if (m.model == sf::Model::cylinder) {
    if (!p.has("axis"))
      p.fail("", "model cylinder needs axis: x, y or [ux, uy, uz] (the part's axis in the module frame)");
    const sdk::Params a = p.child("axis");
    if (a.is_scalar()) {
      m.axis = p.choice("axis", {"x", "y"}) == 0 ? sdk::Vec3::UnitX() : sdk::Vec3::UnitY();
    } else {
      const auto v = p.numbers<3>("axis");
      m.axis = sdk::Vec3(v[0], v[1], v[2]);
      if (!m.axis.allFinite() || m.axis.norm() < 1e-9) p.fail("axis", "expected a direction of non-zero length");
      if (std::abs(m.axis.normalized().z()) > 0.999) p.fail("axis", "the axis cannot be along the tool axis (z)");
      m.axis.normalize();
    }
  } else if (p.has("axis")) {
    p.fail("axis", "only the cylinder model takes an axis");
  }
  return m;
}

const char* model_name(sf::Model m) {
  switch (m) {
    case sf::Model::plane: return "plane";
    case sf::Model::quadric: return "quadric";
    case sf::Model::sphere: return "sphere";
    case sf::Model::cylinder: return "cylinder";
  }
  return "?";
}

class SurfaceFitEstimator final : public sdk::Estimator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"model", sdk::ParamType::string, true, "", nullptr,
       "plane (3 spots) | quadric (6: any smooth skin) | sphere | cylinder (3 with radius_mm, else 4)"},
      {"radius_mm", sdk::ParamType::number, false, "mm", nullptr,
       "sphere, cylinder: the part's radius (CAD or nominal); absent: fitted (one more spot)"},
      {"convex", sdk::ParamType::boolean, false, "", "true",
       "with radius_mm: the skin falls away from the tool (a fuselage from outside); false: concave"},
      {"axis", sdk::ParamType::any, false, "", nullptr,
       "cylinder: the part's axis in the module frame, x | y | [ux, uy, uz] (made perpendicular to the normal)"},
      {"max_incidence_deg", sdk::ParamType::number, false, "deg", "80",
       "largest angle between a beam and the normal accepted", 0.0, 89.9},
  };

  explicit SurfaceFitEstimator(const sdk::CreateContext& ctx)
      : model_(read_model(ctx.params)),
        min_cos_incidence_(std::cos(sdk::deg2rad(ctx.params.number("max_incidence_deg")))) {
    reports_at_drill_point_ = true;
  }

 protected:
  sdk::Result on_set_geometry(std::span<const sdk::Beam> beams, std::string* why) override {
    configured_ = false;
    const std::size_t need = sf::spots_needed(model_);
    if (beams.size() < need) {
      if (why)
        *why = std::string("model ") + model_name(model_.model) + (model_.curvature_known ? " with radius_mm" : "") +
               " needs " + std::to_string(need) + " sensors, the module has " + std::to_string(beams.size()) +
               (model_.model == sf::Model::sphere || model_.model == sf::Model::cylinder
                    ? (model_.curvature_known ? "" : " (give radius_mm: then 3 suffice)")
                    : "");
      return sdk::Result::invalid_input;
    }
    if (!pm::beams_well_formed(beams, need, why)) return sdk::Result::invalid_input;
    count_ = beams.size();
    for (std::size_t i = 0; i < count_; ++i) beams_[i] = beams[i];
    // The drilling point given (before or after this call), else the tool axis through S1's beam origin.
    drill_ = has_drill_point() ? drill_point_mm() : sdk::Vec3(beams[0].origin_mm.x(), beams[0].origin_mm.y(), 0.0);
    configured_ = true;
    return check_layout(why);
  }

  sdk::Result on_set_drill_point(const sdk::Vec3& point_mm, std::string* why) override {
    drill_ = point_mm;
    return configured_ ? check_layout(why) : sdk::Result::ok;
  }

  sdk::Result on_set_noise(std::span<const double> std_mm) override {
    has_noise_ = std_mm.size() == count_;
    for (std::size_t i = 0; has_noise_ && i < count_; ++i) {
      // The spot moves along the beam; the fit reads heights along z.
      heights_std_[i] = std_mm[i] * std::abs(beams_[i].direction.z());
      has_noise_ = std::isfinite(heights_std_[i]) && heights_std_[i] > 0.0;
    }
    return sdk::Result::ok;
  }

  sdk::Result on_estimate(std::span<const double> distances_mm, sdk::PlaneEstimate& out) override {
    if (!configured_) {
      pm::write_invalid(out);
      return sdk::Result::not_configured;
    }
    const std::span<const sdk::Beam> beams(beams_.data(), count_);
    const std::span<sdk::Vec3> spots(spots_.data(), count_);
    if (const sdk::Result r = pm::spots_from_distances(beams, distances_mm, spots); sdk::failed(r)) {
      pm::write_invalid(out);
      return r;
    }
    const sf::SurfaceFit fit = sf::fit_surface(
        model_, spots, has_noise_ ? std::span<const double>(heights_std_.data(), count_) : std::span<const double>{},
        drill_);
    pm::PlaneFrame frame;
    if (!fit.ok || !pm::frame_from_normal(fit.normal, spots[0], spots[1], frame) ||
        !pm::beams_meet_plane(beams, fit.normal, min_cos_incidence_)) {
      pm::write_invalid(out);
      return sdk::Result::degenerate;
    }
    pm::write_estimate(fit.point_mm, frame.R, fit.rms_residual_mm, out);
    out.theta_rx_std_rad = fit.tilt_rx_std_rad;
    out.theta_ry_std_rad = fit.tilt_ry_std_rad;
    return sdk::Result::ok;
  }

 private:
  // The spots at the beams' origins (x, y): does the model give the normal at the drilling point?
  sdk::Result check_layout(std::string* why) const {
    std::array<sdk::Vec3, sdk::kMaxSensors> xy{};
    for (std::size_t i = 0; i < count_; ++i) xy[i] = sdk::Vec3(beams_[i].origin_mm.x(), beams_[i].origin_mm.y(), 0);
    const char* reason = "";
    if (sf::normal_determined(model_, {xy.data(), count_}, drill_, &reason)) return sdk::Result::ok;
    if (why) *why = std::string("model ") + model_name(model_.model) + ": " + reason;
    return sdk::Result::degenerate;
  }

  sf::ModelSpec model_;
  double min_cos_incidence_;
  std::array<sdk::Beam, sdk::kMaxSensors> beams_{};
  std::array<sdk::Vec3, sdk::kMaxSensors> spots_{};
  std::array<double, sdk::kMaxSensors> heights_std_{};
  std::size_t count_ = 0;
  sdk::Vec3 drill_ = sdk::Vec3::Zero();
  bool has_noise_ = false;
  bool configured_ = false;
};

}  // namespace

MINT_PLUGIN(SurfaceFitEstimator, "surface_fit", "1.0.0",
            "normal at the drilling point of a curved skin: least-squares plane, quadric, sphere or cylinder over N "
            "spots; quality = RMS residual in mm")
