#pragma once
// The module's geometry as configured: where the module sits on the flange (F_H_S) and where
// each sensor sits in the module (S_H_Si). Shared by the module plugin and `mint estimate`.
#include <mint/sdk/params.hpp>
#include <mint/sdk/types.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mint::perpendicularity {

struct SensorEntry {
  std::string name;                                   // "S1"
  std::string plugin;                                 // "leuze_odsl8"
  sdk::Pose module_T_sensor = sdk::Pose::Identity();  // S_H_Si; its z axis is the beam
  sdk::Params params;                                 // the sensor plugin's `params:` block
  sdk::Params entry;                                  // the whole entry (for locating errors)
  sdk::Beam beam() const { return {module_T_sensor.translation(), module_T_sensor.linear().col(2)}; }
};

struct Layout {
  sdk::Pose flange_T_module = sdk::Pose::Identity();  // F_H_S
  std::vector<SensorEntry> sensors;                   // S1 first: its spot is the pivot A
  // `drill_point_mm: [x, y]`: where the tool axis (S's z) crosses the sensors' plane, in S.
  // Absent: the pivot is S1's spot (the paper's layout, where S1 sits on the tool axis).
  std::optional<sdk::Vec3> drill_point_mm;
  std::vector<sdk::Beam> beams() const;
};

// `{ xyz_mm: [x, y, z], abc_deg: [a, b, c] }`; abc_deg optional (0, 0, 0).
sdk::Pose read_pose(const sdk::Params& p);

// Reads `mount:`, `sensors:` (3 to sdk::kMaxSensors sensors with unique names) and
// `drill_point_mm` (inside the layout: the convex hull of the beams' origins across S's x, y)
// from the module's params. Throws sdk::ConfigError.
Layout read_layout(const sdk::Params& module_params);

// True when (x, y) lies in the convex hull of the points' (x, y), borders included (1e-6 mm).
bool inside_layout(const sdk::Vec3& point, const std::vector<sdk::Beam>& beams);

}  // namespace mint::perpendicularity
