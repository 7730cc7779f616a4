#pragma once
// Sensor-fault detection for a distance-measuring module: each sample is classified as clean or
// faulty (dropout, not finite, out of range, stuck, jump, stale, device fault) in the cycle it
// arrives, and a latch holds the module's fault until enough clean cycles have followed.
// Fixed size, no allocation, noexcept: called from update().
#include <mint/sdk/result.hpp>
#include <mint/sdk/types.hpp>

#include <cstdint>

namespace mint::perpendicularity {

// The `<module>.fault` channel carries one of these (0 = none).
enum class FaultCode : std::uint8_t {
  none = 0,
  dropout = 1,       // no reading (sensor status no_signal)
  not_finite = 2,    // a "valid" reading that is NaN or infinite
  out_of_range = 3,  // outside the sensor's measuring range (by status or by value)
  stuck = 4,         // the same value, bit for bit, for stuck_cycles cycles
  jump = 5,          // changed faster than max_rate_mm_s since the previous reading
  stale = 6,         // older than max_age (status stale, or an old stamp)
  device = 7,        // the sensor reports a fault, returned an error or threw
  filter = 8,        // the filter failed
  estimator = 9,     // the estimator refused (degenerate geometry, bad input) or failed
  compensator = 10,  // the compensator failed or gave a non-finite increment
};

const char* to_string(FaultCode c) noexcept;
// The log lines of a fault's onset and of its end ("{}": the clean cycles it took), literals for
// the cycle's event queue: "fault out_of_range (3): ...".
const char* fault_onset_message(FaultCode c) noexcept;
const char* fault_cleared_message(FaultCode c) noexcept;

struct DetectorSettings {
  double range_near_mm = 0;  // the sensor's measuring range
  double range_far_mm = 0;
  int stuck_cycles = 0;        // 0 = not checked
  double max_rate_mm_s = 0;    // 0 = not checked
  sdk::TimeNs max_age_ns = 0;  // 0 = not checked
};

// One sensor's detector: classifies each new sample.
class SensorFaultDetector {
 public:
  SensorFaultDetector() = default;
  explicit SensorFaultDetector(const DetectorSettings& s) noexcept : s_(s) {}

  // `sample_result` is what DistanceSensor::sample() returned.
  FaultCode check(const sdk::DistanceSample& s, sdk::Result sample_result, sdk::TimeNs now_ns) noexcept;
  void reset() noexcept;

 private:
  DetectorSettings s_{};
  double last_mm_ = sdk::kNaN;  // the previous finite reading (jump, stuck)
  sdk::TimeNs last_stamp_ns_ = 0;
  int same_count_ = 0;  // readings equal to last_mm_ in a row, the first included
};

// Holds a fault until `recover_cycles` clean cycles in a row have followed it.
class FaultLatch {
 public:
  FaultLatch() = default;
  explicit FaultLatch(int recover_cycles) noexcept : recover_cycles_(recover_cycles) {}

  // This cycle's fault (none if clean); returns the latched fault (none once recovered).
  FaultCode update(FaultCode now) noexcept;
  // A fault found after update() in the same cycle: latched, the clean count starts again.
  void raise(FaultCode f) noexcept {
    active_ = f;
    clean_ = 0;
  }
  FaultCode active() const noexcept { return active_; }
  void reset() noexcept {
    active_ = FaultCode::none;
    clean_ = 0;
  }

 private:
  int recover_cycles_ = 1;
  FaultCode active_ = FaultCode::none;
  int clean_ = 0;
};

}  // namespace mint::perpendicularity
