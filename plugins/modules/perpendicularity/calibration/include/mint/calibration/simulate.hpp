#pragma once
// Simulated calibration data with a known truth, to try `mint calibrate` without a robot and to
// test the fits.
#include <mint/calibration/offsets.hpp>
#include <mint/calibration/plate_readings.hpp>
#include <mint/calibration/pose_fit.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mint::calibration {

// The robot presents the module to a fixed plate: at the home flange pose the module stands
// square to it (tilted by plate_tilt_deg) at `standoff_mm` from the first sensor's origin;
// every pose turns the module about the mean spot by a grid of tilts about the module's x and y
// axes (tilt_steps values from −max_tilt_deg to +max_tilt_deg on each axis) and moves it back
// or forth along the plate normal by each of `standoff_offsets_mm`. Each pose gives `repeats`
// readings per sensor. Then, square at the middle stand-off, the module slides across the plate
// on a slide_steps x slide_steps grid over +-slide_mm along the plate (the module's x and y at
// home): those readings fix the plate's orientation in BASE through the robot's translations,
// which the tilts alone cannot separate from a common turn of all beams.
struct PlateSimulation {
  sdk::Pose home_base_T_flange = sdk::Pose::Identity();
  sdk::Pose flange_T_module = sdk::Pose::Identity();
  std::vector<sdk::Beam> true_flange_beams;         // the truth
  std::vector<double> range_near_mm, range_far_mm;  // per sensor: outside → no reading
  double standoff_mm = 80;
  std::vector<double> standoff_offsets_mm = {-20, 0, 20};
  double max_tilt_deg = 15;
  int tilt_steps = 5;
  std::array<double, 2> plate_tilt_deg = {0.0, 0.0};  // about the module's x, y at home
  double slide_mm = 50;
  int slide_steps = 3;  // 0: no slides
  int repeats = 1;
  double noise_std_mm = 0;    // reading noise, 1 sigma
  double robot_noise_mm = 0;  // error of the reported FIST, 1 sigma per axis
  double robot_noise_deg = 0;
  std::uint64_t seed = 1;
};

struct SimulatedPlateData {
  std::vector<PlateReading> readings;  // base_T_flange as reported (with the robot's noise)
  Plate plate;
  std::size_t poses = 0;
};

SimulatedPlateData simulate_plate_readings(const PlateSimulation& sim);

// The nominal beams moved by exactly the given amounts in random directions: the origin across
// the beam by lateral_mm, along it by zero_mm, the direction turned by angle_deg.
std::vector<sdk::Beam> perturb_beams(const std::vector<sdk::Beam>& nominal, double lateral_mm, double zero_mm,
                                     double angle_deg, std::uint64_t seed);

// Gauge-block readings of sensors that read a + b·x + noise at the references x.
struct GaugeSimulation {
  std::vector<std::string> sensors;
  std::vector<double> reading_at_zero_mm;  // a per sensor
  std::vector<double> slope;               // b per sensor
  std::vector<double> noise_std_mm;        // per sensor
  std::vector<double> references_mm = {60, 70, 80, 90, 100};
  int repeats = 10;
  std::uint64_t seed = 1;
};
std::vector<GaugeReading> simulate_gauge_readings(const GaugeSimulation& sim);
std::string gauge_csv(const std::vector<GaugeReading>& readings);

}  // namespace mint::calibration
