#pragma once
// The correction law of the paper (Eq. 5, 7, 8; docs/conventions.md §Correction law), as pure functions.
//
// The module removes tilt only: it turns the module by the smallest rotation that takes its z
// axis onto the measured plane normal, about the spot A of the first sensor, so the drilling
// point does not move. (Making S coincide with the full plane frame of Eq. 4 would also impose
// a twist about the tool axis that depends only on the sensor layout: with a non-orthogonal
// layout the robot would turn about z for ever. At convergence both readings give S_R_Plane = I.)
#include <mint/sdk/types.hpp>

#include <span>

namespace mint::perpendicularity {

// Eq. 8's "pose the robot is already heading to": the last setpoint composed with the increments
// still in flight (oldest first), each expressed in the flange frame it is applied in.
sdk::Pose predicted_flange(const sdk::Pose& fsoll, std::span<const sdk::Pose> in_flight_oldest_first);

struct TiltError {
  sdk::Vec3 spot_base_mm = sdk::Vec3::Zero();  // A in BASE (Eq. 7: measured at FIST)
  sdk::Vec3 normal_base = sdk::Vec3::UnitZ();  // plane normal in BASE
  // Rotation vector (rad) that takes the module's z onto the normal, in the module frame:
  sdk::Vec3 from_predicted_rad = sdk::Vec3::Zero();  // ... of the predicted pose
  sdk::Vec3 from_measured_rad = sdk::Vec3::Zero();   // ... of the measured pose (FIST)
};

// fist, predicted: flange in BASE; flange_T_module: F_H_S; spot and normal in the module frame
// at the measured pose.
TiltError tilt_error(const sdk::Pose& fist, const sdk::Pose& predicted, const sdk::Pose& flange_T_module,
                     const sdk::Vec3& spot_module_mm, const sdk::Vec3& normal_module);

// The flange increment, in the predicted flange frame, that turns the module by `rotation_rad`
// (rotation vector in the predicted module frame) about `pivot_base_mm`:
//   dF = P^-1 * Trans(A) * R * Trans(-A) * P.
sdk::Pose pivot_increment(const sdk::Pose& predicted, const sdk::Pose& flange_T_module, const sdk::Vec3& rotation_rad,
                          const sdk::Vec3& pivot_base_mm);

// F_H_P: the frame in which that increment is a pure rotation, in the same predicted flange
// frame: origin at the pivot, axes of the module frame S. The increment's rotation vector there is
// `rotation_rad`; its translation is zero (the core masks the increment to rx, ry in this frame).
sdk::Pose pivot_frame(const sdk::Pose& predicted, const sdk::Pose& flange_T_module, const sdk::Vec3& pivot_base_mm);

// The smallest rotation (as a rotation vector) taking unit vector `from` onto unit vector `to`.
sdk::Vec3 rotation_between(const sdk::Vec3& from, const sdk::Vec3& to);

}  // namespace mint::perpendicularity
