#pragma once
// Where a distance sensor's raw reading comes from. A sensor plugin owns one source, made from
// the `source:` entry of its configuration by make_source(); what the plugin does with a reading
// depends on its kind (SourceKind): a true distance goes through the datasheet model, a wire
// signal through the sensor's output stage, a measured distance is used as the device gave it.
//
//   source: sim                                   # the simulated world (needs a sim robot)
//   source: { kind: fixed, distance_mm: 100.0 }  # a constant distance
//   source: { kind: fixed, signal_mA: 12.0 }     # a constant wire signal (signal_V, _counts)
//   source: { kind: replay, file: runs/p/run.csv, column: perp.S1.raw_mm }
//   source: { kind: modbus_tcp, host: 192.168.0.10, port: 502, unit_id: 1, register: 0,
//             register_type: input, encoding: s16, raw_range: [0, 32767],
//             signal_range_mA: [0, 24], poll_ms: 2, timeout_ms: 20, max_age_ms: 30 }
//   source: { kind: serial, device: /dev/ttyUSB0, baud: 115200, protocol: leuze_ascii_mm,
//             max_age_ms: 250 }
//
// The transports (modbus_tcp, serial) run their I/O in a thread of their own, started by
// start() (a sensor's activate) and stopped by stop(); read() only takes the newest value the
// thread published, with its age, without a lock, an allocation or a system call that blocks.
#include <cstdint>
#include <memory>

#include <mint/sdk/plugin.hpp>
#include <mint/sdk/sensor.hpp>

namespace mint::sdk {

enum class SourceKind : std::uint8_t {
  true_distance,      // sim, fixed: the true distance, which the sensor's model must degrade
  recorded_distance,  // replay: a sensor plugin's recorded output, used untouched
  measured_distance,  // serial: the device's own reading in mm; range check and calibration apply
  signal,             // modbus_tcp: the output's wire signal (V, mA, counts), which the
                      // sensor's output stage decodes, out-of-range levels included
};

constexpr const char* to_string(SourceKind k) noexcept {
  switch (k) {
    case SourceKind::true_distance: return "true_distance";
    case SourceKind::recorded_distance: return "recorded_distance";
    case SourceKind::measured_distance: return "measured_distance";
    case SourceKind::signal: return "signal";
  }
  return "unknown";
}

struct SourceReading {
  double distance_mm = kNaN;   // the distance kinds; NaN: no target / no reading
  bool is_model_input = true;  // kind == true_distance (kept for plugins written before `kind`)
  SourceKind kind = SourceKind::true_distance;
  bool stale = false;    // a transport's newest value is older than its max_age_ms
  double signal = kNaN;  // kind == signal: in the unit of DistanceSource::signal_unit()
  TimeNs age_ns = 0;     // how old the value is (transports); 0 for sim, fixed, replay
};

class DistanceSource {
 public:
  virtual ~DistanceSource() = default;
  virtual Result mount(const SensorMount& m) = 0;                       // before activate
  virtual Result read(TimeNs now_ns, SourceReading& out) noexcept = 0;  // in the cycle
  // Transports: start and stop the I/O thread (a sensor's activate and deactivate). Starting a
  // started source does nothing; the destructor stops it.
  virtual Result start() { return Result::ok; }
  virtual void stop() noexcept {}
  // A signal source: "V", "mA" or "counts"; "" for the distance kinds.
  virtual const char* signal_unit() const noexcept { return ""; }
  // End-of-run figures of a transport (reads, timeouts, reconnects, stale reads...).
  virtual void report(ReportSink& /*sink*/) const {}
};

// `source` is the node under the sensor's `source:` key (a string or a map).
std::unique_ptr<DistanceSource> make_source(const Params& source, const CreateContext& ctx);

}  // namespace mint::sdk
