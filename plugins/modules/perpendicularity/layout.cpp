#include "layout.hpp"

#include <mint/sdk/geometry.hpp>
#include <mint/sdk/pose_params.hpp>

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
  return layout;
}

}  // namespace mint::perpendicularity
