#pragma once
// Is a set of plate readings able to calibrate the beams? Checks the geometry of the poses
// before any fit, each failed check with the advice what to add:
// - enough readings per sensor;
// - enough distinct orientations;
// - tilts of the module about two independent axes across the beams (a turn about the beams
//   themselves tells nothing; tilts about one axis leave the other axis's beam angles unknown);
// - a spread of stand-off distances per sensor (without it a turn of a beam and a shift of its
//   origin change the readings alike).
#include <mint/calibration/plate_readings.hpp>

#include <string>
#include <vector>

namespace mint::calibration {

struct PoseSetLimits {
  std::size_t min_readings_per_sensor = 20;
  std::size_t min_orientations = 6;
  double distinct_orientation_deg = 0.5;  // orientations closer than this count as one
  double min_tilt_spread_deg = 2.0;       // 1-sigma spread of the tilts about each axis
  double min_standoff_spread_mm = 2.0;    // 1-sigma spread of each sensor's readings
};

struct PoseSetReport {
  std::vector<std::size_t> readings_per_sensor;
  std::size_t orientations = 0;
  double tilt_spread_major_deg = 0;                  // 1 sigma, about the axis of most tilt
  double tilt_spread_minor_deg = 0;                  // ... about the axis across it (both across the beams)
  sdk::Vec3 minor_axis_module = sdk::Vec3::UnitY();  // module frame
  std::vector<double> standoff_spread_mm;
  std::vector<std::string> problems;  // each ends with what to add
  bool ok() const { return problems.empty(); }
};

PoseSetReport check_pose_set(const std::vector<std::string>& sensor_names, const std::vector<PlateReading>& readings,
                             const sdk::Mat3& flange_R_module, const PoseSetLimits& limits);

}  // namespace mint::calibration
