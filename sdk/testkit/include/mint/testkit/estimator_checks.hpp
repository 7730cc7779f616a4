#pragma once
// Contract checks for estimator plugins, as plain functions (no GoogleTest). Pass a freshly
// created estimator and a layout it accepts. The checks use mint's theta convention
// (n = Ry(theta_ry) * Rx(theta_rx) * e_z; docs/conventions.md §Tilt angles): a single-axis tilt
// must come out exactly.
#include <mint/sdk/estimator.hpp>
#include <mint/testkit/check.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace mint::testkit {

// S1 at the origin, S2 at (l1, 0, 0), S3 at (0, l2, 0), beams along +z (docs/conventions.md §Frames).
inline std::vector<sdk::Beam> orthogonal_layout(double l1_mm, double l2_mm) {
  return {sdk::Beam{{0, 0, 0}, {0, 0, 1}}, sdk::Beam{{l1_mm, 0, 0}, {0, 0, 1}}, sdk::Beam{{0, l2_mm, 0}, {0, 0, 1}}};
}

// The distance along `beam` to the plane through `point` with unit normal `n`.
inline double distance_to_plane(const sdk::Beam& beam, const sdk::Vec3& point, const sdk::Vec3& n) {
  return n.dot(point - beam.origin_mm) / n.dot(beam.direction);
}

// The normal of the convention for a tilt (rx about x, then ry about y, fixed axes).
inline sdk::Vec3 tilted_normal(double rx_rad, double ry_rad) {
  return sdk::Vec3(std::sin(ry_rad) * std::cos(rx_rad), -std::sin(rx_rad), std::cos(ry_rad) * std::cos(rx_rad));
}

inline std::vector<double> distances_to_plane(const std::vector<sdk::Beam>& beams, const sdk::Vec3& point,
                                              const sdk::Vec3& n) {
  std::vector<double> d;
  for (const auto& b : beams) d.push_back(distance_to_plane(b, point, n));
  return d;
}

// Three parallel beams with collinear origins: they lie in one plane, so the spots are always
// collinear. Every estimator must refuse this layout.
inline std::vector<sdk::Beam> coplanar_layout() {
  return {sdk::Beam{{0, 0, 0}, {0, 0, 1}}, sdk::Beam{{10, 0, 0}, {0, 0, 1}}, sdk::Beam{{20, 0, 0}, {0, 0, 1}}};
}

namespace detail {
inline bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

inline void check_refuses_before_geometry(CheckReport& report, sdk::Estimator& e, const std::vector<double>& d,
                                          sdk::PlaneEstimate& out) {
  Check c(report, "estimate() before set_geometry() fails");
  out.valid = true;
  const sdk::Result r = e.estimate(d, out);
  c.expect(sdk::failed(r), str("returned ", sdk::to_string(r)));
  c.expect(!out.valid, "the estimate is marked valid");
}

inline void check_refuses_coplanar_layout(CheckReport& report, sdk::Estimator& e, double plane_distance_mm,
                                          sdk::PlaneEstimate& out) {
  Check c(report, "a layout whose beams lie in one plane is refused, with a reason");
  std::string why;
  const auto bad = coplanar_layout();
  const sdk::Result r = e.set_geometry(bad, &why);
  c.expect(sdk::failed(r), str("set_geometry() returned ", sdk::to_string(r)));
  c.expect(!why.empty(), "no reason given in `why`");
  const std::vector<double> d3(bad.size(), plane_distance_mm);
  out.valid = true;
  c.expect(sdk::failed(e.estimate(d3, out)) && !out.valid, "estimate() on the refused layout succeeded");
  c.expect(sdk::failed(e.set_geometry(coplanar_layout(), nullptr)), "refusing with why == nullptr failed");
}

inline void check_square_plane(CheckReport& report, sdk::Estimator& e, const std::vector<sdk::Beam>& layout,
                               const sdk::Vec3& on_axis, std::vector<double>& d, sdk::PlaneEstimate& out) {
  Check c(report, "a plane square to S's z gives the identity tilt and a proper frame at spot A");
  d = distances_to_plane(layout, on_axis, sdk::Vec3::UnitZ());
  const sdk::Result r = e.estimate(d, out);
  if (!c.expect(r == sdk::Result::ok && out.valid, str("estimate() returned ", sdk::to_string(r)))) return;
  c.expect(near(out.theta_rx_rad, 0, 1e-12) && near(out.theta_ry_rad, 0, 1e-12),
           str("theta ", out.theta_rx_rad, ", ", out.theta_ry_rad, " rad"));
  c.expect((out.normal - sdk::Vec3::UnitZ()).norm() <= 1e-12, "normal is not S's z");
  c.expect((out.R.col(2) - out.normal).norm() <= 1e-12, "R's z column is not the normal");
  c.expect((out.R.transpose() * out.R - sdk::Mat3::Identity()).norm() <= 1e-12, "R is not orthonormal");
  c.expect(near(out.R.determinant(), 1.0, 1e-12), "R is not a rotation (det != 1)");
  c.expect((out.origin_mm - layout[0].point_at(d[0])).norm() <= 1e-9, "origin must be A, the spot of the first beam");
  const sdk::Vec3 ab = layout[1].point_at(d[1]) - layout[0].point_at(d[0]);
  if (std::abs(ab.normalized().x() - 1.0) < 1e-12)
    c.expect((out.R - sdk::Mat3::Identity()).norm() <= 1e-12, "S2 on S's x axis: the plane frame must equal S");
}

inline void check_single_axis_tilts(CheckReport& report, sdk::Estimator& e, const std::vector<sdk::Beam>& layout,
                                    const sdk::Vec3& on_axis, std::vector<double>& d, sdk::PlaneEstimate& out) {
  Check c(report, "a single-axis tilt comes out exactly (about x, about y; -7, 0.5, 3 deg)");
  for (const double deg : {-7.0, 0.5, 3.0}) {
    const double a = deg * 3.14159265358979323846 / 180.0;
    d = distances_to_plane(layout, on_axis, tilted_normal(a, 0.0));
    sdk::Result r = e.estimate(d, out);
    if (c.expect(r == sdk::Result::ok, str("about x ", deg, " deg: ", sdk::to_string(r)))) {
      c.expect(near(out.theta_rx_rad, a, 1e-9) && near(out.theta_ry_rad, 0, 1e-9),
               str("about x ", deg, " deg: got theta_rx ", out.theta_rx_rad, ", theta_ry ", out.theta_ry_rad, " rad"));
      c.expect(out.normal.dot(layout[0].direction) > 0.0, "normal must point away from the module");
    }
    d = distances_to_plane(layout, on_axis, tilted_normal(0.0, a));
    r = e.estimate(d, out);
    if (c.expect(r == sdk::Result::ok, str("about y ", deg, " deg: ", sdk::to_string(r))))
      c.expect(near(out.theta_rx_rad, 0, 1e-9) && near(out.theta_ry_rad, a, 1e-9),
               str("about y ", deg, " deg: got theta_rx ", out.theta_rx_rad, ", theta_ry ", out.theta_ry_rad, " rad"));
  }
}

inline void check_deterministic(CheckReport& report, sdk::Estimator& e, const std::vector<sdk::Beam>& layout,
                                const sdk::Vec3& on_axis, std::vector<double>& d) {
  Check c(report, "same input, same output (no hidden state)");
  d = distances_to_plane(layout, on_axis, tilted_normal(0.02, -0.03));
  sdk::PlaneEstimate first, second;
  const bool ok = e.estimate(d, first) == sdk::Result::ok && e.estimate(d, second) == sdk::Result::ok;
  if (c.expect(ok, "estimate() failed on a tilted plane"))
    c.expect(
        first.theta_rx_rad == second.theta_rx_rad && first.theta_ry_rad == second.theta_ry_rad && first.R == second.R,
        "two calls with the same distances differ");
}

inline void check_bad_distances(CheckReport& report, sdk::Estimator& e, const std::vector<double>& d,
                                sdk::PlaneEstimate& out) {
  Check c(report, "NaN, infinite or a wrong count of distances fail and leave the estimate invalid");
  auto bad = d;
  bad[d.size() - 1] = sdk::kNaN;
  out.valid = true;
  c.expect(sdk::failed(e.estimate(bad, out)) && !out.valid, "a NaN distance was accepted");
  bad = d;
  bad[0] = std::numeric_limits<double>::infinity();
  out.valid = true;
  c.expect(sdk::failed(e.estimate(bad, out)) && !out.valid, "an infinite distance was accepted");
  std::vector<double> short_d(d.begin(), d.end() - 1);
  out.valid = true;
  c.expect(sdk::failed(e.estimate(short_d, out)) && !out.valid, "one distance too few was accepted");
}

// `bad` is a valid set of distances; its first becomes NaN for the failing calls.
inline void check_estimate_does_not_allocate(CheckReport& report, sdk::Estimator& e, std::vector<double> good,
                                             std::vector<double> bad, CountAllocations count_allocations) {
  Check c(report, "estimate() does not allocate (valid and failing calls)");
  if (!count_allocations) {
    c.not_checked(kNoAllocationCounter);
    return;
  }
  struct Call {
    sdk::Estimator* e;
    std::vector<double> good, bad;
    sdk::PlaneEstimate out;
    sdk::Result good_result, bad_result;
  } call{&e, std::move(good), std::move(bad), {}, {}, {}};
  call.bad[0] = sdk::kNaN;
  const std::uint64_t n_alloc = count_allocations(
      [](void* p) {
        auto* k = static_cast<Call*>(p);
        for (int i = 0; i < 100; ++i) {
          k->good_result = k->e->estimate(k->good, k->out);
          k->bad_result = k->e->estimate(k->bad, k->out);
        }
      },
      &call);
  c.expect(n_alloc == 0, str(n_alloc, " allocations in 200 calls"));
  c.expect(call.good_result == sdk::Result::ok && sdk::failed(call.bad_result), "results changed under counting");
}
}  // namespace detail

inline CheckReport estimator_checks(sdk::Estimator& e, const std::vector<sdk::Beam>& layout,
                                    double plane_distance_mm = 50.0, CountAllocations count_allocations = nullptr) {
  CheckReport report;
  sdk::PlaneEstimate out;
  std::vector<double> d(layout.size(), plane_distance_mm);
  detail::check_refuses_before_geometry(report, e, d, out);
  detail::check_refuses_coplanar_layout(report, e, plane_distance_mm, out);
  {
    Check c(report, "accepts the given layout");
    std::string why;
    const sdk::Result r = e.set_geometry(layout, &why);
    if (!c.expect(r == sdk::Result::ok, str("set_geometry() returned ", sdk::to_string(r), ": ", why))) return report;
  }
  const sdk::Vec3 on_axis(0, 0, plane_distance_mm);
  detail::check_square_plane(report, e, layout, on_axis, d, out);
  detail::check_single_axis_tilts(report, e, layout, on_axis, d, out);
  detail::check_deterministic(report, e, layout, on_axis, d);
  detail::check_bad_distances(report, e, d, out);
  detail::check_estimate_does_not_allocate(report, e, distances_to_plane(layout, on_axis, tilted_normal(0.01, 0.02)), d,
                                           count_allocations);
  {
    Check c(report, "still works after the failures");
    d = distances_to_plane(layout, on_axis, sdk::Vec3::UnitZ());
    c.expect(e.estimate(d, out) == sdk::Result::ok && out.valid, "estimate() fails now");
  }
  return report;
}

// --- Curved skins (docs/estimators.md, surface_fit): an estimator configured for the skin must
// give the normal at the drilling point D where the tool axis (S's z through D) meets it.

// A sphere or a cylinder (axis along S's x or y before the tilt) of radius R; convex: the skin
// falls away from the tool (its centre beyond the skin).
struct CurvedSkin {
  enum class Kind { sphere, cylinder_x, cylinder_y } kind = Kind::sphere;
  double radius_mm = 2000.0;
  bool convex = true;
};

// The distance along `beam` to the skin whose point on the tool axis is Q = (D.x, D.y, d0) and
// whose normal there is tilted_normal(rx, ry); the cylinder's axis is its nominal one made
// perpendicular to that normal. Closed form (the roots of |across(o + s d - C)|^2 = R^2).
inline double distance_to_skin(const sdk::Beam& beam, const CurvedSkin& skin, const sdk::Vec3& drill, double d0,
                               double rx_rad, double ry_rad) {
  const sdk::Vec3 n = tilted_normal(rx_rad, ry_rad);
  const sdk::Vec3 q(drill.x(), drill.y(), d0);
  const sdk::Vec3 centre = q + (skin.convex ? 1.0 : -1.0) * skin.radius_mm * n;
  sdk::Vec3 axis = sdk::Vec3::Zero();
  if (skin.kind != CurvedSkin::Kind::sphere) {
    const sdk::Vec3 a0 = skin.kind == CurvedSkin::Kind::cylinder_x ? sdk::Vec3::UnitX() : sdk::Vec3::UnitY();
    axis = (a0 - a0.dot(n) * n).normalized();
  }
  auto across = [&](const sdk::Vec3& v) { return sdk::Vec3(v - v.dot(axis) * axis); };
  const sdk::Vec3 w = across(beam.origin_mm - centre), dp = across(beam.direction);
  const double a = dp.squaredNorm(), b = w.dot(dp), c = w.squaredNorm() - skin.radius_mm * skin.radius_mm;
  const double root = std::sqrt(b * b - a * c);
  return skin.convex ? (-b - root) / a : (-b + root) / a;  // entering from outside; leaving from inside
}

inline std::vector<double> distances_to_skin(const std::vector<sdk::Beam>& beams, const CurvedSkin& skin,
                                             const sdk::Vec3& drill, double d0, double rx_rad, double ry_rad) {
  std::vector<double> d;
  for (const auto& b : beams) d.push_back(distance_to_skin(b, skin, drill, d0, rx_rad, ry_rad));
  return d;
}

// `e` was created for `skin` (its model and radius) and given `layout` and `drill`
// (set_drill_point) by the caller. Square and tilted tools (up to 3 deg): the reported tilt is the
// skin's at D within `tolerance_rad`, and the origin is D's point on the skin within 1e-6 mm x R.
inline CheckReport curved_skin_checks(sdk::Estimator& e, const std::vector<sdk::Beam>& layout, const CurvedSkin& skin,
                                      const sdk::Vec3& drill, double tolerance_rad, double d0_mm = 50.0) {
  CheckReport report;
  Check c(report, str("the normal at the drilling point on a ", skin.convex ? "convex " : "concave ",
                      skin.kind == CurvedSkin::Kind::sphere ? "sphere" : "cylinder", " of R ", skin.radius_mm,
                      " mm (square and tilted up to 3 deg)"));
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double tilts[][2] = {{0, 0}, {1.0, 0}, {0, -2.0}, {1.5, 1.0}, {-3.0, 2.0}};
  for (const auto& t : tilts) {
    const double rx = t[0] * kDeg, ry = t[1] * kDeg;
    const auto d = distances_to_skin(layout, skin, drill, d0_mm, rx, ry);
    sdk::PlaneEstimate out;
    const sdk::Result r = e.estimate(d, out);
    if (!c.expect(r == sdk::Result::ok && out.valid, str("tilt (", t[0], ", ", t[1], ") deg: ", sdk::to_string(r))))
      continue;
    c.expect(detail::near(out.theta_rx_rad, rx, tolerance_rad) && detail::near(out.theta_ry_rad, ry, tolerance_rad),
             str("tilt (", t[0], ", ", t[1], ") deg: got (", out.theta_rx_rad / kDeg, ", ", out.theta_ry_rad / kDeg,
                 ") deg"));
    c.expect((out.origin_mm - sdk::Vec3(drill.x(), drill.y(), d0_mm)).norm() <= 1e-6 * skin.radius_mm,
             str("tilt (", t[0], ", ", t[1], ") deg: origin (", out.origin_mm.x(), ", ", out.origin_mm.y(), ", ",
                 out.origin_mm.z(), ") is not the drilling point on the skin"));
  }
  return report;
}

}  // namespace mint::testkit
