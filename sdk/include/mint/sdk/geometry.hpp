#pragma once
// Geometry helpers every plugin needs: KUKA XYZ-ABC poses and small conversions.
// KUKA ABC: R = Rz(A) * Ry(B) * Rx(C), angles in degrees at the edge, radians inside.
#include <mint/sdk/types.hpp>

#include <cmath>
#include <numbers>

namespace mint::sdk {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;

constexpr double deg2rad(double deg) noexcept { return deg * kRadPerDeg; }
constexpr double rad2deg(double rad) noexcept { return rad * kDegPerRad; }

// A pose as the controller writes it: X, Y, Z in mm, A, B, C in degrees.
struct KukaPose {
  double x_mm = 0, y_mm = 0, z_mm = 0;
  double a_deg = 0, b_deg = 0, c_deg = 0;
};

inline Mat3 rotation_from_abc_rad(double a, double b, double c) {
  return (Eigen::AngleAxisd(a, Vec3::UnitZ()) * Eigen::AngleAxisd(b, Vec3::UnitY()) *
          Eigen::AngleAxisd(c, Vec3::UnitX()))
      .toRotationMatrix();
}

// Z-Y-X Euler angles (A, B, C) in radians of a rotation matrix. At gimbal lock (|B| = 90 deg)
// C is set to zero and A takes the whole rotation about z.
inline Vec3 abc_rad_from_rotation(const Mat3& R) {
  const double b = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::abs(std::cos(b)) < 1e-12) {
    return {std::atan2(-R(0, 1), R(1, 1)), b, 0.0};
  }
  return {std::atan2(R(1, 0), R(0, 0)), b, std::atan2(R(2, 1), R(2, 2))};
}

inline Pose pose_from_kuka(const KukaPose& k) {
  Pose p = Pose::Identity();
  p.linear() = rotation_from_abc_rad(deg2rad(k.a_deg), deg2rad(k.b_deg), deg2rad(k.c_deg));
  p.translation() = Vec3(k.x_mm, k.y_mm, k.z_mm);
  return p;
}

inline KukaPose kuka_from_pose(const Pose& p) {
  const Vec3 abc = abc_rad_from_rotation(p.linear());
  return {p.translation().x(), p.translation().y(), p.translation().z(),
          rad2deg(abc.x()),    rad2deg(abc.y()),    rad2deg(abc.z())};
}

// The nearest rigid transform: the rotation re-orthonormalised (through a normalised quaternion).
// Long chains of composed increments drift from orthonormality by rounding; an Isometry's
// inverse() assumes orthonormality, so a drifting pose feeds its error back through every
// correction computed from it. Call this on poses that accumulate.
inline Pose rigid(const Pose& p) {
  Pose out = p;
  out.linear() = Eigen::Quaterniond(p.linear()).normalized().toRotationMatrix();
  return out;
}

// The rotation angle of a rotation matrix, in [0, pi].
inline double rotation_angle_rad(const Mat3& R) { return Eigen::AngleAxisd(R).angle(); }

}  // namespace mint::sdk
