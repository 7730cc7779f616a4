#pragma once
// Readings of the module's sensors on a flat plate, each with the flange pose it was taken at.
//
// CSV: `x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,sensor,reading_mm` — FIST (B_H_F, KUKA X Y Z A B C)
// and one sensor's reading; several rows may share a pose (one per sensor, repeated readings).
// An empty or nan reading (no target) is skipped.
#include <mint/calibration/error.hpp>
#include <mint/sdk/csv.hpp>
#include <mint/sdk/types.hpp>

#include <string>
#include <vector>

namespace mint::calibration {

struct PlateReading {
  sdk::Pose base_T_flange = sdk::Pose::Identity();  // FIST when the reading was taken
  std::size_t sensor = 0;                           // index into the layout's sensors
  double reading_mm = 0;                            // calibrated distance along the beam
  int line = 0;                                     // CSV line, for messages
};

// `sensor_names` in layout order; a row naming another sensor is an error.
std::vector<PlateReading> plate_readings_from(const sdk::CsvTable& table, const std::vector<std::string>& sensor_names);
std::vector<PlateReading> read_plate_csv(const std::string& path, const std::vector<std::string>& sensor_names);

// The CSV text of readings (the inverse of plate_readings_from), 6 decimals in mm and degrees.
std::string plate_csv(const std::vector<PlateReading>& readings, const std::vector<std::string>& sensor_names);

}  // namespace mint::calibration
