#pragma once
// A distance-sensor plugin built from a device description: reads the common parameters
// (source, preset, overrides, output, adc_bits), owns the source and the datasheet model,
// publishes <instance>.raw_mm, .true_mm, .status and .signal_<unit>.
// Each sensor plugin (banner_q50, leuze_odsl8, wenglor_cp08, sdk/examples/acme_laser, every
// `mint new-plugin sensor` skeleton) is this class with its own figures:
//
// Example, compiled by the test docs.snippets (at file scope):
//   constexpr mint::sensor_model::DeviceDescription kDevice{
//       .model = "ACME AL-300", .datasheet = {30.0, 300.0, 0.005, 0.01, 0.06, 1.0},
//       .default_output = mint::sensor_model::OutputKind::current, .supports_current = true};
//   MINT_DATASHEET_SENSOR(AcmeLaser, kDevice, "acme_laser", "0.1.0", "ACME AL-300 laser, 30..300 mm")
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/sensor.hpp>
#include <mint/sdk/serial_framing.hpp>
#include <mint/sdk/sources.hpp>
#include <mint/sensor_model/datasheet_model.hpp>
#include <mint/sensor_model/fault_injection.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace mint::sensor_model {

// What a device is, as its datasheet (and the paper) say. An aggregate: write it with designated
// initializers, naming only what differs from the defaults below.
struct DeviceDescription {
  const char* model = "";  // "Leuze ODSL 8", for the report
  Figures datasheet{};     // preset: datasheet
  Figures paper{};         // preset: paper (the paper's measured repeatability); unset = datasheet
  OutputKind default_output = OutputKind::voltage;
  bool supports_voltage = true;
  bool supports_current = false;
  bool supports_digital = false;
  double rail_tolerance_v = 0.01;   // voltage output: readings this close to a rail are out of range
  double digital_count_mm = 0.001;  // digital output: one count
  std::int64_t digital_max_code = 0x7FFFFFFF;
  std::int64_t digital_zero_code = 0;  // digital output: the code at digital_zero_mm (its scale's zero)
  double digital_zero_mm = 0.0;        // ... the distance it stands for (0: the code is the absolute distance)
  // The codes it sends instead of a distance, with their meaning (none: 0 = below the range,
  // digital_max_code = above it / no target).
  std::array<DigitalCode, kMaxDigitalCodes> digital_codes{};
  // The device's own serial framings, offered to `source: { kind: serial, protocol: NAME }`
  // (<mint/sdk/serial_framing.hpp>; a framing in counts is decoded by the digital output).
  std::span<const sdk::SerialFramingEntry> serial_framings{};
  int default_adc_bits = 16;  // the receiving analog input
  double max_sample_time_us = 50.0;
};

// The parameters every datasheet sensor takes (the plugin's kParams).
inline constexpr sdk::ParamSpec kDatasheetSensorParams[] = {
    {"source", sdk::ParamType::any, true, "", nullptr,
     "where the reading comes from: sim | {kind: fixed, distance_mm | signal_V | signal_mA | signal_counts} | "
     "{kind: replay, file, column, index} | {kind: modbus_tcp, host, port, unit_id, register, "
     "register_type, encoding, word_order, raw_range, signal_range_V|_mA|_counts, poll_ms, timeout_ms, "
     "max_age_ms} | {kind: serial, device, baud, stop_bits, protocol, max_age_ms} (docs/sensors.md)"},
    {"preset", sdk::ParamType::string, false, "", "datasheet",
     "datasheet | paper (the paper's repeatability after calibration, no linearity error)"},
    {"range_near_mm", sdk::ParamType::number, false, "mm", nullptr, "override: near end of the measuring range", 0.0,
     1e6},
    {"range_far_mm", sdk::ParamType::number, false, "mm", nullptr, "override: far end of the measuring range", 0.0,
     1e6},
    {"resolution_mm", sdk::ParamType::number, false, "mm", nullptr,
     "override: the device's output step (0 = continuous)", 0.0, 1e3},
    {"noise_std_mm", sdk::ParamType::number, false, "mm", nullptr, "override: repeatability, one standard deviation",
     0.0, 1e3},
    {"linearity_mm", sdk::ParamType::number, false, "mm", nullptr, "override: amplitude of the linearity error", 0.0,
     1e3},
    {"response_time_ms", sdk::ParamType::number, false, "ms", nullptr,
     "override: time constant of the first-order response", 0.0, 1e5},
    {"output", sdk::ParamType::string, false, "", nullptr,
     "voltage (0-10 V) | current (4-20 mA, NE 43) | digital, as the device offers"},
    {"adc_bits", sdk::ParamType::integer, false, "bit", nullptr, "resolution of the receiving analog input; 0 = ideal",
     0.0, 32.0},
    {"max_sample_time_us", sdk::ParamType::number, false, "us", nullptr,
     "the longest sample() may take (contract check)", 0.1, 1e6},
    {"faults", sdk::ParamType::list, false, "", nullptr,
     "injected faults [{kind, at_s, for_s, value_mm or busy_ms}] (docs/safety.md); none when absent"},
    {"calibration", sdk::ParamType::map, false, "", nullptr,
     "reading correction from `mint calibrate offsets`: {offset_mm, gain}; corrected = offset_mm + gain * reading "
     "(docs/calibration.md)"},
};

class DatasheetSensor : public sdk::DistanceSensor {
 public:
  DatasheetSensor(const sdk::CreateContext& ctx, const DeviceDescription& device);
  sdk::SensorSpec spec() const noexcept override;
  void report(sdk::ReportSink& sink) const override;

  const DatasheetModel& model() const noexcept { return *model_; }

 protected:
  sdk::Result on_mount(const sdk::SensorMount& m) override;
  sdk::Result on_activate() override;    // starts a transport's I/O thread
  sdk::Result on_deactivate() override;  // ... and stops it
  sdk::Result on_sample(sdk::TimeNs now_ns, sdk::DistanceSample& out) override;

 private:
  // A reading the device measured itself (serial): its range check, then the calibration.
  ModelReading measured(double mm) const noexcept;

  const DeviceDescription& device_;
  std::string preset_;
  std::unique_ptr<sdk::DistanceSource> source_;
  std::unique_ptr<DatasheetModel> model_;
  FaultInjector injector_;
  sdk::Channels& channels_;
  sdk::OwnedChannel ch_raw_;
  sdk::OwnedChannel ch_true_;
  sdk::OwnedChannel ch_status_;
  sdk::OwnedChannel ch_signal_;
  double max_sample_time_us_ = 50.0;
  double calibration_offset_mm_ = 0.0;  // `calibration:` corrected = offset + gain * reading
  double calibration_gain_ = 1.0;
  sdk::TimeNs last_ns_ = 0;
  bool has_last_ = false;
  std::array<std::uint64_t, 6> status_counts_{};  // by Validity
};

}  // namespace mint::sensor_model

// A distance-sensor plugin that is its device description: the class CLASS (in an unnamed
// namespace) built on DatasheetSensor with DEVICE, and its MINT_PLUGIN record. DEVICE must have
// static storage (a namespace-scope constexpr DeviceDescription).
#define MINT_DATASHEET_SENSOR(CLASS, DEVICE, NAME, VERSION, SUMMARY)                        \
  namespace {                                                                               \
  class CLASS final : public ::mint::sensor_model::DatasheetSensor {                        \
   public:                                                                                  \
    static constexpr const auto& kParams = ::mint::sensor_model::kDatasheetSensorParams;    \
    explicit CLASS(const ::mint::sdk::CreateContext& ctx) : DatasheetSensor(ctx, DEVICE) {} \
  };                                                                                        \
  }                                                                                         \
  MINT_PLUGIN(CLASS, NAME, VERSION, SUMMARY)
