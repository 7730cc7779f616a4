#pragma once
// Distance sensor kind: one beam, one distance per cycle, with a validity status.
//
// A sensor plugin is the datasheet model of a device (range, resolution, noise, linearity,
// response time, out-of-range signal, output scaling). Where the raw signal comes from is its
// source: `sim` (the simulated world), `replay` (a recorded run), `fixed`, or a real transport.
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

namespace mint::sdk {

// Where the sensor is: given by the module that owns it, before activate().
struct SensorMount {
  std::string_view name;  // "S1"
  Pose flange_T_sensor;   // F_H_Si: the sensor frame in the flange frame; beam along +z
  Pose module_T_sensor;   // S_H_Si: the sensor frame in the module frame
};

// The static figures a sensor declares (from its datasheet and configuration).
struct SensorSpec {
  double range_near_mm = 0.0;  // measuring range, nearest distance
  double range_far_mm = 0.0;   // measuring range, farthest distance
  double resolution_mm = 0.0;
  double noise_std_mm = 0.0;  // repeatability as one standard deviation
  double response_time_ms = 0.0;
  double max_sample_time_us = 50.0;  // the longest sample() may take (contract-checked)
};

class DistanceSensor : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::sensor;

  Result mount(const SensorMount& m) noexcept {
    try {
      return on_mount(m);
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  // Takes this cycle's reading. Never blocks longer than spec().max_sample_time_us, never
  // allocates. On failure `out.status` says why and `out.distance_mm` is NaN.
  Result sample(TimeNs now_ns, DistanceSample& out) noexcept {
    try {
      return on_sample(now_ns, out);
    } catch (...) {
      out = DistanceSample{kNaN, kNaN, now_ns, Validity::fault};
      return Result::plugin_threw;
    }
  }
  virtual SensorSpec spec() const noexcept = 0;

 protected:
  virtual Result on_mount(const SensorMount& m) = 0;
  virtual Result on_sample(TimeNs now_ns, DistanceSample& out) = 0;
};

}  // namespace mint::sdk
