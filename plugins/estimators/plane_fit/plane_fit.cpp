// Least-squares plane through N >= 3 spots: uses every sensor of a redundant module and reports
// how far the spots are from one plane.
#include <mint/plane_math/beams.hpp>
#include <mint/plane_math/estimate.hpp>
#include <mint/plane_math/plane_fit.hpp>
#include <mint/plane_math/plane_frame.hpp>
#include <mint/plane_math/spots.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>

#include <array>
#include <cmath>

namespace {

using namespace mint;
namespace pm = mint::plane_math;

class PlaneFit final : public sdk::Estimator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"min_spread_ratio", sdk::ParamType::number, false, "", "0.005",
       "smallest sqrt(middle/largest eigenvalue) of the spots' covariance accepted; below it the "
       "spots are collinear",
       0.0, 1.0},
      {"max_incidence_deg", sdk::ParamType::number, false, "deg", "80",
       "largest angle between a beam and the plane normal accepted", 0.0, 89.9},
  };

  explicit PlaneFit(const sdk::CreateContext& ctx)
      : min_spread_ratio_(ctx.params.number("min_spread_ratio")),
        min_cos_incidence_(std::cos(sdk::deg2rad(ctx.params.number("max_incidence_deg")))) {}

 protected:
  sdk::Result on_set_geometry(std::span<const sdk::Beam> beams, std::string* why) override {
    configured_ = false;
    if (!pm::beams_well_formed(beams, 3, why)) return sdk::Result::invalid_input;
    if (pm::beams_coplanar(beams)) {
      if (why) *why = "all beams lie in one plane: their spots are always collinear";
      return sdk::Result::degenerate;
    }
    count_ = beams.size();
    for (std::size_t i = 0; i < count_; ++i) beams_[i] = beams[i];
    away_ = pm::mean_direction(beams);
    configured_ = true;
    return sdk::Result::ok;
  }

  sdk::Result on_estimate(std::span<const double> distances_mm, sdk::PlaneEstimate& out) override {
    if (!configured_) {
      pm::write_invalid(out);
      return sdk::Result::not_configured;
    }
    const std::span<const sdk::Beam> beams(beams_.data(), count_);
    const std::span<sdk::Vec3> spots(spots_.data(), count_);
    const sdk::Result r = pm::spots_from_distances(beams, distances_mm, spots);
    if (sdk::failed(r)) {
      pm::write_invalid(out);
      return r;
    }
    pm::PlaneFitResult fit;
    pm::PlaneFrame frame;
    if (!pm::fit_plane(spots, fit) || !(fit.spread_ratio >= min_spread_ratio_)) {
      pm::write_invalid(out);
      return sdk::Result::degenerate;
    }
    const sdk::Vec3 n = fit.normal.dot(away_) < 0.0 ? sdk::Vec3(-fit.normal) : fit.normal;
    if (!pm::frame_from_normal(n, spots[0], spots[1], frame) || !pm::beams_meet_plane(beams, n, min_cos_incidence_)) {
      pm::write_invalid(out);
      return sdk::Result::degenerate;
    }
    // Origin stays A, the spot of S1, as for the other estimators (the point being drilled).
    // With more than 3 beams it lies off the fitted plane by its residual.
    pm::write_estimate(spots[0], frame.R, fit.rms_residual_mm, out);
    return sdk::Result::ok;
  }

 private:
  double min_spread_ratio_;
  double min_cos_incidence_;
  std::array<sdk::Beam, sdk::kMaxSensors> beams_{};
  std::array<sdk::Vec3, sdk::kMaxSensors> spots_{};
  std::size_t count_ = 0;
  sdk::Vec3 away_ = sdk::Vec3::UnitZ();
  bool configured_ = false;
};

}  // namespace

MINT_PLUGIN(PlaneFit, "plane_fit", "1.0.0", "least-squares plane through N >= 3 spots; quality = RMS residual in mm")
