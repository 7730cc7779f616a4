#pragma once
// Sensor offset and gain from readings at known distances (a gauge-block stack).
//
// Per sensor, the readings y at reference distances x are fitted by least squares with the line
// y = a + b·x (the references are exact, the readings carry the noise). The correction that
// turns a reading back into a distance is its inverse:
//   corrected_mm = offset_mm + gain · reading_mm,   offset_mm = −a/b,  gain = 1/b.
// This is what a sensor's `calibration: { offset_mm, gain }` parameter applies.
#include <mint/calibration/error.hpp>
#include <mint/sdk/csv.hpp>

#include <string>
#include <vector>

namespace mint::calibration {

struct GaugeReading {
  std::string sensor;
  double reference_mm = 0;  // the gauge stack's distance
  double reading_mm = 0;    // what the sensor read
};

struct OffsetFit {
  std::string sensor;
  std::size_t readings = 0;
  std::size_t references = 0;     // distinct reference distances
  double reading_at_zero_mm = 0;  // a: the fitted line y = a + b·x
  double slope = 1;               // b
  double offset_mm = 0;           // the correction: corrected = offset_mm + gain·reading
  double gain = 1;
  double residual_rms_mm = 0;  // of the corrected readings against the references
  double max_abs_residual_mm = 0;
  // Pooled standard deviation of repeated readings at the same reference (NaN when no reference
  // was read twice), scaled by the gain: the sensor's repeatability after calibration.
  double repeatability_mm = 0;
  std::size_t repeatability_dof = 0;  // readings − references that were read more than once
  // The fit's residual is much larger than the repeatability: the sensor is not linear over the
  // references (or a block was misread).
  bool nonlinear_warning = false;
};

// Reads `sensor,reference_mm,reading_mm` rows (more columns are allowed; rows whose reading is
// empty or nan are skipped). Throws sdk::CsvError (the file) or CalibrationError (the data).
std::vector<GaugeReading> read_gauge_csv(const std::string& path);
std::vector<GaugeReading> gauge_readings_from(const sdk::CsvTable& table);

// One fit per sensor, in order of first appearance. Throws CalibrationError when a sensor has
// fewer than two distinct references or fewer than three readings.
std::vector<OffsetFit> fit_offsets(const std::vector<GaugeReading>& readings);

}  // namespace mint::calibration
