#pragma once
// The YAML snippets `mint calibrate` writes: to paste into (or compare with) a configuration.
#include <mint/calibration/offsets.hpp>
#include <mint/calibration/pose_fit.hpp>

#include <string>
#include <vector>

namespace mint::calibration {

// One line per sensor: `S1: { calibration: { offset_mm: ..., gain: ... } }` — the `calibration`
// map goes into that sensor's `params:`.
std::string offsets_yaml(const std::vector<OffsetFit>& fits, const std::string& source);

// The sensor frame S_H_Si for a fitted beam (flange frame) in the module mounted at F_H_S:
// origin the beam's origin, z the beam; the rotation is the nominal one turned by the smallest
// rotation that takes the nominal z onto the fitted beam (the turn about the beam is not
// observable and is kept nominal).
sdk::Pose module_T_sensor_from_beam(const sdk::Pose& flange_T_module, const sdk::Pose& nominal_module_T_sensor,
                                    const sdk::Beam& flange_beam);

// `sensors:` with `- { name: S1, pose: { xyz_mm: [...], abc_deg: [...] } }` per sensor (module
// frame, for the configured mount), and each F_H_Si as a comment.
std::string poses_yaml(const std::vector<std::string>& names, const sdk::Pose& flange_T_module,
                       const std::vector<sdk::Pose>& nominal_module_T_sensor, const PoseFit& fit,
                       const std::string& source);

}  // namespace mint::calibration
