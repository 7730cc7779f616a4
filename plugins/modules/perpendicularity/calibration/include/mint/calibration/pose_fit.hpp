#pragma once
// The sensors' beams in the flange frame (F_H_Si) from readings on a flat plate of unknown
// position, taken at known flange poses: no other metrology system.
//
// Model. Sensor i's beam starts at o_i and runs along the unit vector d_i (flange frame); its
// calibrated reading r puts the spot at o_i + r·d_i. The plate is the plane n·p = c in BASE
// (n unit, pointing along the beams, away from the module). At flange pose (R, t) the model
// reading is
//     r_model = (c − n·(t + R·o_i)) / (n·R·d_i)
// and the fit minimises Σ (r_model − r)² over every o_i, d_i, n and c (Levenberg–Marquardt).
//
// What is observable (see docs/calibration.md):
// - d_i (2 angles) and o_i across the beam (2 mm): yes, when the plate is seen at several
//   tilts about two axes AND at several stand-off distances (a lateral shift of the origin and a
//   turn of the beam change the readings alike unless the reading itself varies).
// - o_i along the beam (the reading's zero): the differences between sensors, yes (they are what
//   tilts a square plate's estimate); the common part moves every spot along the beams together,
//   which the plate's unknown offset c absorbs to first order. That gauge freedom is fixed
//   explicitly: ZeroGauge::first_sensor keeps the first sensor's zero at its nominal value and
//   estimates the others relative to it; ZeroGauge::all_nominal keeps every zero nominal
//   (trust the gauge-block offsets and the CAD positions of the sensors' datums).
// - Rotation of a sensor frame about its own beam: not observable, not a parameter.
#include <mint/calibration/plate_readings.hpp>
#include <mint/sdk/types.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mint::calibration {

// The plate: n·p = offset_mm in BASE.
struct Plate {
  sdk::Vec3 normal = sdk::Vec3::UnitZ();
  double offset_mm = 0;
};

enum class ZeroGauge { first_sensor, all_nominal };

struct PoseFitOptions {
  ZeroGauge zeros = ZeroGauge::first_sensor;
  int max_iterations = 100;
  // Reading noise (1 sigma) assumed for the predicted uncertainties; the larger of this and the
  // fit's own residual sigma is used. 0: the residual sigma only.
  double noise_std_mm = 0;
  // A parameter combination whose column-scaled singular value is below this fraction of the
  // largest is not observed by the pose set: the fit refuses.
  double rank_tolerance = 1e-6;
  // The module frame in the flange (F_R_S): the implied tilt accuracy is given about its axes.
  sdk::Mat3 flange_R_module = sdk::Mat3::Identity();
};

struct SensorPoseFit {
  std::size_t readings = 0;
  sdk::Beam nominal;  // flange frame
  sdk::Beam fitted;   // flange frame
  double residual_rms_mm = 0;
  double max_abs_residual_mm = 0;
  int worst_line = 0;  // CSV line of the largest residual
  // Predicted 1-sigma uncertainty (largest over the two axes across the beam).
  double direction_std_deg = 0;
  double lateral_std_mm = 0;
  double zero_std_mm = 0;  // along the beam; 0 when fixed by the gauge
  bool zero_fixed = false;
  // Fitted minus nominal.
  double direction_change_deg = 0;
  double lateral_change_mm = 0;  // across the nominal beam
  double zero_change_mm = 0;     // along the nominal beam
};

struct PoseFit {
  std::vector<SensorPoseFit> sensors;
  Plate plate;
  std::size_t readings = 0;
  std::size_t parameters = 0;
  int iterations = 0;
  bool converged = false;
  double residual_rms_mm = 0;  // sqrt(SSR / (readings − parameters))
  double sigma_mm = 0;         // noise level used for the uncertainties
  double relative_singular_min = 0;
  // The perpendicularity estimate's 1-sigma error caused by the calibration's own uncertainty:
  // the plane through the spots, plate square to the module at the mean stand-off, as tilts
  // about the module's x and y axes.
  double tilt_rx_std_deg = 0;
  double tilt_ry_std_deg = 0;
};

// The pose set does not determine some parameters: the message says which and what to add.
class PoseSetError : public CalibrationError {
 public:
  using CalibrationError::CalibrationError;
};

// Throws PoseSetError (rank-deficient, no convergence) or CalibrationError (bad input).
PoseFit fit_sensor_poses(const std::vector<std::string>& sensor_names,
                         const std::vector<sdk::Beam>& nominal_flange_beams, const std::vector<PlateReading>& readings,
                         const PoseFitOptions& options);

// The model reading of one sensor at one flange pose (NaN when the beam is parallel to the
// plate or points away from it). Shared with the simulator so both use one model.
double model_reading_mm(const sdk::Beam& flange_beam, const sdk::Pose& base_T_flange, const Plate& plate);

}  // namespace mint::calibration
