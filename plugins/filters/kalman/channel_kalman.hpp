#pragma once
// One channel's Kalman filter on a distance: constant-velocity (state: distance, rate) or
// constant-position (state: distance) model. Plain data, no allocation.
namespace mint::kalman {

enum class Model { constant_position, constant_velocity };

// Process noise covariance of one step of length dt.
struct ProcessNoise {
  double q00 = 0, q01 = 0, q11 = 0;
};
// constant_velocity: piecewise-constant white acceleration of std sigma (mm/s^2):
//   Q = sigma^2 [dt^4/4, dt^3/2; dt^3/2, dt^2].
// constant_position: random-walk distance whose rate has std sigma (mm/s): Q = sigma^2 dt^2.
ProcessNoise process_noise(Model model, double sigma, double dt);

class ChannelKalman {
 public:
  bool initialized() const { return initialized_; }
  double distance_mm() const { return x0_; }
  double rate_mm_per_s() const { return x1_; }
  double variance_mm2() const { return p00_; }

  // First valid reading: distance = z, rate = 0 with the given uncertainty.
  void initialize(double z_mm, double variance_mm2, double rate_sigma_mm_per_s);
  void predict(Model model, double dt, const ProcessNoise& q);
  void correct(double z_mm, double variance_mm2);
  void clear() { initialized_ = false; }

 private:
  double x0_ = 0, x1_ = 0;              // distance (mm), rate (mm/s)
  double p00_ = 0, p01_ = 0, p11_ = 0;  // covariance
  bool initialized_ = false;
};

}  // namespace mint::kalman
