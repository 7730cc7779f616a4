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
// What a sensor declares of itself: its datasheet, as the contract checks (sdk/testkit) hold
// it to. Every figure is checked against what the sensor does.
struct SensorSpec {
  double range_near_mm = 0.0;        // measuring range, nearest distance
  double range_far_mm = 0.0;         // measuring range, farthest distance
  double resolution_mm = 0.0;        // the smallest step of a reading (device and receiving input)
  double noise_std_mm = 0.0;         // repeatability as one standard deviation
  double response_time_ms = 0.0;     // time constant of a first-order response; 0 = immediate
  double max_sample_time_us = 50.0;  // the longest sample() may take (contract-checked)
  double linearity_mm = 0.0;         // the largest deterministic error over the range
  // The output stage a wire signal (a source of kind signal: modbus_tcp, or `fixed` with
  // signal_V / signal_mA / signal_counts) is decoded through; "" = read as distances only.
  const char* signal_unit = "";      // "V", "mA" or "counts"; a string with static storage
  double signal_at_near = kNaN;      // the signal at range_near_mm
  double signal_at_far = kNaN;       // the signal at range_far_mm
  double signal_below_range = kNaN;  // what the device outputs for a target too near
  double signal_above_range = kNaN;  // ... too far, or no target at all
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
