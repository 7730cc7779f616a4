#pragma once
// The compact DFP of configs/dfp_sim.yaml as calibration input: module mounted 550 mm down the
// flange's z, three beams along z at (0,0), (20,0), (0,20) mm; Wenglor range 50-110 mm.
#include <mint/calibration/simulate.hpp>
#include <mint/sdk/geometry.hpp>

#include <string>
#include <vector>

namespace mint::calibration::testing {

inline sdk::Pose dfp_mount() { return sdk::pose_from_kuka({0, 0, 550, 0, 0, 0}); }

inline std::vector<std::string> dfp_names() { return {"S1", "S2", "S3"}; }

inline std::vector<sdk::Pose> dfp_module_T_sensors() {
  return {sdk::pose_from_kuka({0, 0, 0, 0, 0, 0}), sdk::pose_from_kuka({20, 0, 0, 0, 0, 0}),
          sdk::pose_from_kuka({0, 20, 0, 0, 0, 0})};
}

inline std::vector<sdk::Beam> dfp_flange_beams() {
  std::vector<sdk::Beam> out;
  for (const auto& s : dfp_module_T_sensors()) {
    const sdk::Pose f = dfp_mount() * s;
    out.push_back({f.translation(), f.linear().col(2)});
  }
  return out;
}

// A plate simulation of the DFP: truth = nominal moved by the given amounts (S1's zero kept).
inline PlateSimulation dfp_simulation(const std::vector<sdk::Beam>& truth) {
  PlateSimulation sim;
  sim.home_base_T_flange = sdk::pose_from_kuka({1200, 0, 0, 0, 0, 0});
  sim.flange_T_module = dfp_mount();
  sim.true_flange_beams = truth;
  sim.range_near_mm = {50, 50, 50};
  sim.range_far_mm = {110, 110, 110};
  sim.standoff_mm = 80;
  sim.plate_tilt_deg = {0.7, -0.4};
  return sim;
}

// Truth: lateral 0.3 mm, zero 0.05 mm (not for S1: the gauge), beam turned by 0.5 deg.
inline std::vector<sdk::Beam> dfp_truth(std::uint64_t seed) {
  auto t = perturb_beams(dfp_flange_beams(), 0.3, 0.05, 0.5, seed);
  const auto nominal = dfp_flange_beams();
  const sdk::Vec3 d = nominal[0].direction;
  t[0].origin_mm -= d.dot(t[0].origin_mm - nominal[0].origin_mm) * d;
  return t;
}

}  // namespace mint::calibration::testing
