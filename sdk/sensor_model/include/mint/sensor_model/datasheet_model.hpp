#pragma once
// The datasheet model of a one-beam distance sensor: what a true distance becomes by the time a
// controller has read it from the device's output.
//
//   true distance -> range check (vendor's out-of-range signal) -> response (first order)
//   -> linearity error (smooth, deterministic) -> repeatability (gaussian, 1 sigma)
//   -> device resolution (quantisation) -> output signal (V, mA or counts, saturating)
//   -> receiving input's quantisation (ADC) -> decoded back to mm, or to an out-of-range status.
//
// No allocation, no exception after construction: step() runs in the cycle.
#include <mint/sdk/types.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>

namespace mint::sensor_model {

// The device's figures, in mm and ms.
struct Figures {
  double range_near_mm = 0.0;
  double range_far_mm = 0.0;
  double resolution_mm = 0.0;     // the device's own output step; 0 = continuous
  double noise_std_mm = 0.0;      // repeatability as one standard deviation
  double linearity_mm = 0.0;      // amplitude of the deterministic error over the range
  double response_time_ms = 0.0;  // time constant of the first-order response; 0 = immediate
};

// How a datasheet states repeatability: as one standard deviation, at 2 sigma (about 95 %), at
// 3 sigma (99.7 %), or as a peak-to-peak band (taken as +-3 sigma). Figures::noise_std_mm is
// one standard deviation: write `one_sigma(0.02, Repeatability::two_sigma)` for "20 um (2 sigma)".
enum class Repeatability : std::uint8_t { one_sigma, two_sigma, three_sigma, peak_to_peak };

constexpr double one_sigma(double repeatability_mm, Repeatability stated) noexcept {
  switch (stated) {
    case Repeatability::one_sigma: return repeatability_mm;
    case Repeatability::two_sigma: return repeatability_mm / 2.0;
    case Repeatability::three_sigma: return repeatability_mm / 3.0;
    case Repeatability::peak_to_peak: return repeatability_mm / 6.0;
  }
  return repeatability_mm;
}

enum class OutputKind : std::uint8_t { voltage, current, digital };

constexpr const char* to_string(OutputKind k) noexcept {
  switch (k) {
    case OutputKind::voltage: return "voltage";
    case OutputKind::current: return "current";
    case OutputKind::digital: return "digital";
  }
  return "unknown";
}

// A code a digital output sends instead of a distance, and what it means.
struct DigitalCode {
  std::int64_t code = -1;  // -1: unused
  sdk::Validity status = sdk::Validity::no_signal;
};
inline constexpr std::size_t kMaxDigitalCodes = 6;

// How a digital output maps distance to code: code = zero_code + (distance - zero_mm) / count_mm,
// the device's error codes (none: code 0 = below the range, max_code = above it / no target).
struct DigitalScale {
  double count_mm = 0.001;
  std::int64_t max_code = 0x7FFFFFFF;
  std::int64_t zero_code = 0;  // the code at zero_mm
  double zero_mm = 0.0;        // 0: the code is the absolute distance (+ zero_code)
  std::array<DigitalCode, kMaxDigitalCodes> codes{};
};

// How the output carries a distance and the out-of-range signal, and how the receiving input
// digitises it. Signal units: V, mA or counts. The signal rises from near to far.
struct OutputStage {
  OutputKind kind = OutputKind::voltage;
  const char* unit = "V";
  double signal_at_near = 0.0;
  double signal_at_far = 10.0;
  double physical_min = 0.0;  // the output saturates here (supply rail, driver limit)
  double physical_max = 10.0;
  double below_level = 0.0;       // what the device drives when the target is too near
  double above_level = 10.0;      // ... too far, or no target at all
  double below_threshold = 0.0;   // the receiver reads signal <= this as below_range
  double above_threshold = 10.0;  // ... and signal >= this as above_range
  double lsb = 0.0;               // receiver's quantisation step in signal units; 0 = ideal
  // A digital output's own codes for "no distance" (a device that sends 262 075 for "too near"
  // above its measuring codes): matched exactly, before the thresholds. Unused entries: code < 0.
  std::array<DigitalCode, kMaxDigitalCodes> codes{};
};

// 0-10 V over the range. The output cannot leave its rails, so saturation at a rail is the only
// out-of-range signal: a reading within `rail_tolerance_v` of a rail is out of range.
OutputStage voltage_0_10(double rail_tolerance_v, int adc_bits);
// 4-20 mA over the range with NAMUR NE 43 signalling: 3.8 mA below the range, 20.5 mA above
// it, 21.0 mA no target; the receiver's input spans 0-24 mA.
OutputStage current_4_20_ne43(int adc_bits);
// A digital value: the absolute distance in counts of `count_mm`; code 0 = below range, code
// `max_code` = above range / no target.
OutputStage digital_counts(double count_mm, double near_mm, double far_mm, std::int64_t max_code);
// A digital value on the device's own scale (its zero code) with its own error codes: a code in
// `codes` means its status; without a below_range (above_range) code, 0 (max_code) stands for it.
// Codes outside the measuring codes [code at near - 0.5, code at far + 0.5] are out of range.
OutputStage digital_output(const DigitalScale& scale, double near_mm, double far_mm);

struct ModelReading {
  double distance_mm = sdk::kNaN;   // NaN unless status is valid
  double signal = sdk::kNaN;        // the output as the receiver digitised it
  double variance_mm2 = sdk::kNaN;  // noise + quantisation variance of a valid reading
  sdk::Validity status = sdk::Validity::no_signal;
};

class DatasheetModel {
 public:
  // Throws std::invalid_argument for inconsistent figures (near >= far, negative noise, ...).
  DatasheetModel(const Figures& figures, const OutputStage& output, std::uint64_t seed);

  // One reading. `true_mm` is the true distance along the beam (NaN: nothing in the beam),
  // `dt_ns` the time since the previous step (<= 0: the first step, the response starts settled).
  ModelReading step(double true_mm, sdk::TimeNs dt_ns) noexcept;
  void reset() noexcept { settled_ = false; }  // forget the response's state

  // The pieces, for tests and documentation.
  double linearity_error_mm(double distance_mm) const noexcept;
  double signal_from_mm(double distance_mm) const noexcept;  // linear, no saturation
  double mm_from_signal(double signal) const noexcept;
  double quantise(double value, double step) const noexcept;
  double output_lsb_mm() const noexcept;  // the receiver's step expressed in mm
  // Variance of a valid reading: repeatability plus the two uniform quantisation errors.
  double variance_mm2() const noexcept;
  double response_alpha(sdk::TimeNs dt_ns) const noexcept;

  // A signal read from the device's output by a receiver outside mint (a transport's wire
  // signal, in the output's unit): the out-of-range levels become a status, a signal in the
  // range a distance. NaN: no_signal. The receiver's own quantisation is already in `signal`.
  ModelReading decode_signal(double signal) const noexcept;

  const Figures& figures() const noexcept { return figures_; }
  const OutputStage& output() const noexcept { return output_; }

 private:
  sdk::Validity decode(double signal) const noexcept;

  Figures figures_;
  OutputStage output_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double filtered_mm_ = 0.0;
  bool settled_ = false;
};

}  // namespace mint::sensor_model
