#pragma once
// Fault injection for simulated sensors: the `faults:` list of a sensor's parameters turns its
// clean readings into the faults mint must survive, at given (run) times, so every fault can be
// run as a scenario (configs/faults/) and tested.
//
//   faults:
//     - { kind: stuck, at_s: 2.0, for_s: 1.0 }        # for_s absent = until the end of the run
//     - { kind: jump, at_s: 4.0, for_s: 0.5, value_mm: 8 }
//
// Kinds: dropout (no reading), nan, inf (a "valid" reading that is not finite), out_of_range
// (a "valid" reading at value_mm, default 100 mm beyond the far end of the range), stuck (the
// last reading before the fault, bit for bit, freshly stamped), jump (value_mm, default 10, added),
// stale (the last reading before the fault, with its old stamp), error (sample() returns
// Result::fault), throw (sample() throws), overrun (sample() spins busy_ms, default 5), stall
// (sample() sleeps busy_ms: a hung driver, for the watchdog).
#include <mint/sdk/params.hpp>
#include <mint/sdk/result.hpp>
#include <mint/sdk/types.hpp>

#include <cstdint>
#include <vector>

namespace mint::sensor_model {

enum class InjectedFault : std::uint8_t {
  dropout,
  nan,
  inf,
  out_of_range,
  stuck,
  jump,
  stale,
  error,
  raise,
  overrun,
  stall
};

struct FaultWindow {
  InjectedFault kind = InjectedFault::dropout;
  sdk::TimeNs start_ns = 0;
  sdk::TimeNs end_ns = 0;  // exclusive
  double value = 0;        // value_mm or busy_ms, by kind
};

class FaultInjector {
 public:
  FaultInjector() = default;
  // `faults` is the node under the sensor's `faults:` key; `range_far_mm` sets the default
  // out_of_range value. Throws a located ConfigError on a bad entry.
  FaultInjector(const sdk::Params& faults, double range_far_mm);

  bool empty() const noexcept { return windows_.empty(); }
  const std::vector<FaultWindow>& windows() const noexcept { return windows_; }

  // Turns this cycle's clean reading (and the result the sensor would return) into the faulty
  // one when a fault is active at now_ns. Throws for kind `throw`, on purpose.
  sdk::Result apply(sdk::TimeNs now_ns, sdk::DistanceSample& out, sdk::Result clean);

 private:
  std::vector<FaultWindow> windows_;  // a few entries, checked in order every cycle
  sdk::DistanceSample held_{};        // the last clean reading before a stuck/stale fault began
};

}  // namespace mint::sensor_model
