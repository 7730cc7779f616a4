#pragma once
// Value types shared by the host and all plugins. All fixed size: the cycle never allocates.
// Units: millimetres and radians inside; degrees only at the edges (KUKA ABC, people).
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace mint::sdk {

using Pose = Eigen::Isometry3d;  // homogeneous transform, translation in mm
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Monotonic time of the cycle, in nanoseconds since the start of the run.
using TimeNs = std::int64_t;

// Why a measurement is or is not usable. Sensors report the vendor's out-of-range signal as a
// status, never as a clamped distance.
enum class Validity : std::uint8_t {
  valid = 0,
  below_range,  // target nearer than the measuring range (vendor's "too near" signal)
  above_range,  // target farther than the range, or no target (vendor's "no target" signal)
  no_signal,    // no reading at all (dropout, transport down)
  stale,        // the newest reading is older than allowed
  fault,        // the device or the plugin reports a fault
};

constexpr const char* to_string(Validity v) noexcept {
  switch (v) {
    case Validity::valid: return "valid";
    case Validity::below_range: return "below_range";
    case Validity::above_range: return "above_range";
    case Validity::no_signal: return "no_signal";
    case Validity::stale: return "stale";
    case Validity::fault: return "fault";
  }
  return "unknown";
}

// One distance reading of one sensor.
struct DistanceSample {
  double distance_mm = kNaN;   // NaN unless status == valid
  double variance_mm2 = kNaN;  // the sensor model's noise variance for this reading
  TimeNs stamp_ns = 0;         // when the reading was taken
  Validity status = Validity::no_signal;
  bool valid() const noexcept { return status == Validity::valid; }
};

// A sensor's beam: it starts at `origin_mm` and measures along the unit vector `direction`.
struct Beam {
  Vec3 origin_mm = Vec3::Zero();
  Vec3 direction = Vec3::UnitZ();
  Vec3 point_at(double distance_mm) const { return origin_mm + distance_mm * direction; }
};

// The most sensors one module may have; fixes buffer sizes so the cycle does not allocate.
inline constexpr std::size_t kMaxSensors = 8;

// The surface estimated in the module frame S (paper Eq. 4, docs/conventions.md §Plane frame):
// origin = the point the tool turns about: the spot A of the first sensor, or, once the
// estimator was given a drilling point (Estimator::set_drill_point), the point where the tool
// axis meets the estimated surface; R = S_R_Plane with columns x, y, z; z is the surface normal
// at the origin, pointing away from the module.
struct PlaneEstimate {
  Vec3 origin_mm = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  Vec3 normal = Vec3::UnitZ();
  // Rotation about S's x and y that takes S's z onto the normal (docs/conventions.md §Tilt angles).
  double theta_rx_rad = 0.0;
  double theta_ry_rad = 0.0;
  // Estimator-specific quality figure: e.g. RMS residual in mm for plane_fit, the condition
  // figure of the spot triangle for vectorial. Smaller is better; NaN if not computed.
  double quality = kNaN;
  bool valid = false;
  // One standard deviation of theta_rx / theta_ry from the sensors' noise (Estimator::set_noise),
  // to first order; NaN when the estimator does not compute it.
  double theta_rx_std_rad = kNaN;
  double theta_ry_std_rad = kNaN;
};

// What the robot interface reports each cycle.
struct RobotState {
  TimeNs stamp_ns = 0;            // host time at which the state was received
  std::uint64_t ipoc = 0;         // controller timestamp (RSI IPOC) or the tick count in simulation
  Pose fist = Pose::Identity();   // measured flange pose in BASE (encoders)
  Pose fsoll = Pose::Identity();  // last setpoint of the flange in BASE
  std::int32_t late_replies = 0;  // controller's count of late replies (RSI <Delay D>)
  bool valid = false;
};

// Incremental correction of the flange, expressed in the current flange frame (RSI RKorr in
// relative mode). `delta` maps the new flange frame into the current one: F(i)_H_F(i+1).
struct Correction {
  Pose delta = Pose::Identity();
  bool stop_requested = false;  // ask the robot to end the motion (RSI <Stop>1</Stop>)
  static Correction zero() { return Correction{}; }
};

// Limits the robot interface enforces and announces to modules (per cycle).
struct RobotLimits {
  double max_step_translation_mm = 0.0;  // per-cycle increment limit, translation
  double max_step_rotation_rad = 0.0;    // per-cycle increment limit, rotation angle
  int transport_delay_cycles = 0;        // cycles between sending an increment and its effect
};

}  // namespace mint::sdk
