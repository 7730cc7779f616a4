#include "layout.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/pose_params.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace mint::perpendicularity {

std::vector<sdk::Beam> Layout::beams() const {
  std::vector<sdk::Beam> out;
  out.reserve(sensors.size());
  for (const auto& s : sensors) out.push_back(s.beam());
  return out;
}

sdk::Pose read_pose(const sdk::Params& p) { return sdk::pose_from_params(p); }

Layout read_layout(const sdk::Params& params) {
  Layout layout;
  layout.flange_T_module = read_pose(params.child("mount"));
  const auto entries = params.list("sensors");
  if (entries.size() < 3 || entries.size() > sdk::kMaxSensors)
    params.fail("sensors", "expected 3 to " + std::to_string(sdk::kMaxSensors) + " sensors, got " +
                               std::to_string(entries.size()));
  std::set<std::string> names;
  for (const auto& e : entries) {
    e.reject_unknown_keys({"name", "plugin", "pose", "params"});
    SensorEntry s;
    s.name = e.string("name");
    if (!names.insert(s.name).second) e.fail("name", "sensor name '" + s.name + "' is used twice");
    s.plugin = e.string("plugin");
    s.module_T_sensor = read_pose(e.child("pose"));
    s.params = e.child_or_empty("params");
    s.entry = e;
    layout.sensors.push_back(std::move(s));
  }
  if (params.has("drill_point_mm")) {
    const auto d = params.numbers<2>("drill_point_mm");
    const sdk::Vec3 point(d[0], d[1], 0.0);
    if (!point.allFinite()) params.fail("drill_point_mm", "expected two finite numbers (mm)");
    if (!inside_layout(point, layout.beams()))
      params.fail("drill_point_mm",
                  fmt::format("({}, {}) mm lies outside the sensors' layout (the polygon of their beams' origins): "
                              "the normal there would be extrapolated",
                              d[0], d[1]));
    layout.drill_point_mm = point;
  }
  return layout;
}

bool inside_layout(const sdk::Vec3& point, const std::vector<sdk::Beam>& beams) {
  // Andrew's monotone chain: the hull counter-clockwise, then the point left of every edge.
  std::vector<Eigen::Vector2d> pts;
  for (const auto& b : beams) pts.emplace_back(b.origin_mm.x(), b.origin_mm.y());
  std::sort(pts.begin(), pts.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> hull;
  for (int pass = 0; pass < 2; ++pass) {
    const std::size_t start = hull.size();
    for (const auto& p : pts) {
      while (hull.size() >= start + 2 && cross(hull[hull.size() - 2], hull.back(), p) <= 0) hull.pop_back();
      hull.push_back(p);
    }
    hull.pop_back();
    std::reverse(pts.begin(), pts.end());
  }
  const Eigen::Vector2d q(point.x(), point.y());
  constexpr double kTolerance = 1e-6;
  if (hull.size() < 3) {  // the beams' origins on one line: on that segment only
    const Eigen::Vector2d a = pts.front(), b = pts.back();
    const double len = (b - a).norm();
    if (len == 0.0) return (q - a).norm() <= kTolerance;
    const double t = (q - a).dot(b - a) / (len * len);
    return std::abs(cross(a, b, q)) / len <= kTolerance && t >= -kTolerance / len && t <= 1 + kTolerance / len;
  }
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    if (cross(a, b, q) / (b - a).norm() < -kTolerance) return false;
  }
  return true;
}

}  // namespace mint::perpendicularity
