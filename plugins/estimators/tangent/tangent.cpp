// The tangent estimator (paper Eq. 1, docs/conventions.md §Tilt angles): two angles from two
// distance differences, for the orthogonal layout only (parallel beams along S's z, S2 offset along x, S3 offset along
// y).
#include <mint/plane_math/beams.hpp>
#include <mint/plane_math/estimate.hpp>
#include <mint/plane_math/plane_frame.hpp>
#include <mint/plane_math/spots.hpp>
#include <mint/plane_math/tilt.hpp>
#include <mint/sdk/estimator.hpp>
#include <mint/sdk/geometry.hpp>

#include <array>
#include <cmath>
#include <sstream>

namespace {

using namespace mint;
namespace pm = mint::plane_math;

// Shorter levers than this make Eq. 1 meaningless whatever the tolerances say.
constexpr double kMinLeverMm = 1.0;

class Tangent final : public sdk::Estimator {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"parallel_tolerance_deg", sdk::ParamType::number, false, "deg", "0.05",
       "largest angle between a beam and S's +z for the layout to count as orthogonal", 0.0, 10.0},
      {"layout_tolerance_mm", sdk::ParamType::number, false, "mm", "0.05",
       "largest sideways offset (S2 off S's x axis, S3 off S's y axis) accepted", 0.0, 100.0},
      {"max_incidence_deg", sdk::ParamType::number, false, "deg", "80",
       "largest angle between a beam and the plane normal accepted", 0.0, 89.9},
  };

  explicit Tangent(const sdk::CreateContext& ctx)
      : parallel_tolerance_rad_(sdk::deg2rad(ctx.params.number("parallel_tolerance_deg"))),
        layout_tolerance_mm_(ctx.params.number("layout_tolerance_mm")),
        min_cos_incidence_(std::cos(sdk::deg2rad(ctx.params.number("max_incidence_deg")))) {}

 protected:
  sdk::Result on_set_geometry(std::span<const sdk::Beam> beams, std::string* why) override {
    configured_ = false;
    if (beams.size() != 3) {
      if (why) *why = "tangent needs exactly 3 beams (S1, S2, S3), got " + std::to_string(beams.size());
      return sdk::Result::invalid_input;
    }
    if (!pm::beams_well_formed(beams, 3, why)) return sdk::Result::invalid_input;
    for (std::size_t i = 0; i < 3; ++i) {
      const sdk::Vec3& d = beams[i].direction;
      const double off_z = std::atan2(std::hypot(d.x(), d.y()), d.z());
      if (off_z > parallel_tolerance_rad_) {
        return refuse(why, "beam S" + std::to_string(i + 1) + " is " + deg(off_z) +
                               " deg off S's +z (parallel_tolerance_deg " + deg(parallel_tolerance_rad_) +
                               "): use vectorial for this layout");
      }
    }
    const sdk::Vec3 s2 = beams[1].origin_mm - beams[0].origin_mm;
    const sdk::Vec3 s3 = beams[2].origin_mm - beams[0].origin_mm;
    if (std::abs(s2.y()) > layout_tolerance_mm_)
      return refuse(why, "S2 is " + mm(s2.y()) + " mm off S's x axis through S1 (layout_tolerance_mm " +
                             mm(layout_tolerance_mm_) + "): use vectorial for this layout");
    if (std::abs(s3.x()) > layout_tolerance_mm_)
      return refuse(why, "S3 is " + mm(s3.x()) + " mm off S's y axis through S1 (layout_tolerance_mm " +
                             mm(layout_tolerance_mm_) + "): use vectorial for this layout");
    if (std::abs(s2.x()) < kMinLeverMm || std::abs(s3.y()) < kMinLeverMm)
      return refuse(why, "levers L1 = " + mm(s2.x()) + " mm, L2 = " + mm(s3.y()) + " mm; both must be at least 1 mm");
    for (std::size_t i = 0; i < 3; ++i) beams_[i] = beams[i];
    lever_x_mm_ = s2.x();
    lever_y_mm_ = s3.y();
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
    // Eq. 1 reads the beams as exactly parallel to z: heights measured from S's z = 0, so a
    // sensor mounted deeper or higher than S1 is still fine.
    const double h1 = beams_[0].origin_mm.z() + distances_mm[0];
    const double h2 = beams_[1].origin_mm.z() + distances_mm[1];
    const double h3 = beams_[2].origin_mm.z() + distances_mm[2];
    const pm::Tilt tilt{std::atan((h3 - h1) / lever_y_mm_), -std::atan((h2 - h1) / lever_x_mm_)};
    const sdk::Mat3 R = pm::rotation_from_tilt(tilt);
    const double condition = pm::triangle_condition(p[0], p[1], p[2]);
    if (!std::isfinite(tilt.rx_rad) || !std::isfinite(tilt.ry_rad) ||
        !pm::beams_meet_plane(beams_, R.col(2), min_cos_incidence_)) {
      pm::write_invalid(out);
      return sdk::Result::degenerate;
    }
    pm::write_estimate(p[0], R, condition, out);
    out.theta_rx_rad = tilt.rx_rad;  // exactly Eq. 1, not re-derived from the normal
    out.theta_ry_rad = tilt.ry_rad;
    return sdk::Result::ok;
  }

 private:
  static sdk::Result refuse(std::string* why, std::string text) {
    if (why) *why = std::move(text);
    return sdk::Result::invalid_input;
  }
  static std::string deg(double rad) { return number(sdk::rad2deg(rad)); }
  static std::string mm(double v) { return number(v); }
  static std::string number(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

  double parallel_tolerance_rad_;
  double layout_tolerance_mm_;
  double min_cos_incidence_;
  std::array<sdk::Beam, 3> beams_{};
  double lever_x_mm_ = 0.0;  // L1: S2's offset from S1 along x
  double lever_y_mm_ = 0.0;  // L2: S3's offset from S1 along y
  bool configured_ = false;
};

}  // namespace

MINT_PLUGIN(Tangent, "tangent", "1.0.0",
            "theta_rx, theta_ry from two distance differences (paper Eq. 1, orthogonal layout)")
