// The vectorial estimator (paper Eq. 4-6, docs/conventions.md §Plane frame): the plane frame from
// the three measured spots.
#include <mint/plane_math/beams.hpp>
#include <mint/plane_math/estimate.hpp>
#include <mint/plane_math/plane_frame.hpp>
#include <mint/plane_math/spots.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>

#include <array>
#include <cmath>

namespace {

using namespace mint;
namespace pm = mint::plane_math;

class Vectorial final : public sdk::Estimator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"max_condition", sdk::ParamType::number, false, "", "100",
       "largest spot-triangle condition figure accepted (1 = equilateral, 1.155 = square module)", 1.0, 1e12},
      {"max_incidence_deg", sdk::ParamType::number, false, "deg", "80",
       "largest angle between a beam and the plane normal accepted", 0.0, 89.9},
  };

  explicit Vectorial(const sdk::CreateContext& ctx)
      : max_condition_(ctx.params.number("max_condition")),
        min_cos_incidence_(std::cos(sdk::deg2rad(ctx.params.number("max_incidence_deg")))) {}

 protected:
  sdk::Result on_set_geometry(std::span<const sdk::Beam> beams, std::string* why) override {
    configured_ = false;
    if (beams.size() != 3) {
      if (why)
        *why = "vectorial needs exactly 3 beams, got " + std::to_string(beams.size()) + " (use plane_fit for more)";
      return sdk::Result::invalid_input;
    }
    if (!pm::beams_well_formed(beams, 3, why)) return sdk::Result::invalid_input;
    if (pm::beams_coplanar(beams)) {
      if (why) *why = "the three beams lie in one plane: their spots are always collinear";
      return sdk::Result::degenerate;
    }
    for (std::size_t i = 0; i < 3; ++i) beams_[i] = beams[i];
    away_ = pm::mean_direction(beams);
    configured_ = true;
    return sdk::Result::ok;
  }

  sdk::Result on_estimate(std::span<const double> distances_mm, sdk::PlaneEstimate& out) override {
    if (!configured_) {
      pm::write_invalid(out);
      return sdk::Result::not_configured;
    }
    std::array<sdk::Vec3, 3> p;
    const sdk::Result r = pm::spots_from_distances(beams_, distances_mm, p);
    if (sdk::failed(r)) {
      pm::write_invalid(out);
      return r;
    }
    const double condition = pm::triangle_condition(p[0], p[1], p[2]);
    pm::PlaneFrame frame;
    if (!(condition <= max_condition_) || !pm::frame_from_three_points(p[0], p[1], p[2], away_, frame) ||
        !pm::beams_meet_plane(beams_, frame.R.col(2), min_cos_incidence_)) {
      pm::write_invalid(out);
      return sdk::Result::degenerate;
    }
    pm::write_estimate(p[0], frame.R, condition, out);
    return sdk::Result::ok;
  }

 private:
  double max_condition_;
  double min_cos_incidence_;
  std::array<sdk::Beam, 3> beams_{};
  sdk::Vec3 away_ = sdk::Vec3::UnitZ();
  bool configured_ = false;
};

}  // namespace

MINT_PLUGIN(Vectorial, "vectorial", "1.0.0",
            "plane frame from the three measured spots (paper Eq. 4-6, any beam layout)")
