#include <mint/sensor_model/datasheet_model.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mint::sensor_model {

OutputStage voltage_0_10(double rail_tolerance_v, int adc_bits) {
  OutputStage s;
  s.kind = OutputKind::voltage;
  s.unit = "V";
  s.signal_at_near = 0.0;
  s.signal_at_far = 10.0;
  s.physical_min = 0.0;
  s.physical_max = 10.0;
  s.below_level = 0.0;
  s.above_level = 10.0;
  s.below_threshold = rail_tolerance_v;
  s.above_threshold = 10.0 - rail_tolerance_v;
  s.lsb = adc_bits > 0 ? 10.0 / std::ldexp(1.0, adc_bits) : 0.0;
  return s;
}

OutputStage current_4_20_ne43(int adc_bits) {
  OutputStage s;
  s.kind = OutputKind::current;
  s.unit = "mA";
  s.signal_at_near = 4.0;
  s.signal_at_far = 20.0;
  s.physical_min = 3.8;  // NE 43: the measuring signal saturates at 3.8 and 20.5 mA
  s.physical_max = 20.5;
  s.below_level = 3.8;
  s.above_level = 21.0;  // NE 43 "failure high": used for "no target / beyond the range"
  s.below_threshold = 3.9;
  s.above_threshold = 20.45;
  s.lsb = adc_bits > 0 ? 24.0 / std::ldexp(1.0, adc_bits) : 0.0;
  return s;
}

OutputStage digital_counts(double count_mm, double near_mm, double far_mm, std::int64_t max_code) {
  OutputStage s;
  s.kind = OutputKind::digital;
  s.unit = "counts";
  s.signal_at_near = near_mm / count_mm;  // the value is the absolute distance in counts
  s.signal_at_far = far_mm / count_mm;
  s.physical_min = 1.0;
  s.physical_max = static_cast<double>(max_code - 1);
  s.below_level = 0.0;
  s.above_level = static_cast<double>(max_code);
  s.below_threshold = 0.5;
  s.above_threshold = static_cast<double>(max_code) - 0.5;
  s.lsb = 1.0;
  return s;
}

OutputStage digital_output(const DigitalScale& d, double near_mm, double far_mm) {
  OutputStage s = digital_counts(d.count_mm, near_mm, far_mm, d.max_code);
  const double zero = static_cast<double>(d.zero_code) - d.zero_mm / d.count_mm;
  s.signal_at_near += zero;
  s.signal_at_far += zero;
  s.codes = d.codes;
  bool below = false, above = false;
  for (const auto& c : d.codes) {
    if (c.code < 0) continue;
    if (c.status == sdk::Validity::below_range && !below) s.below_level = static_cast<double>(c.code), below = true;
    if (c.status == sdk::Validity::above_range && !above) s.above_level = static_cast<double>(c.code), above = true;
  }
  if (below || above) {  // error codes of its own: a code beyond the measuring codes is out of range
    s.physical_min = s.signal_at_near;
    s.physical_max = s.signal_at_far;
    s.below_threshold = s.signal_at_near - 0.5;
    s.above_threshold = s.signal_at_far + 0.5;
  }
  return s;
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

DatasheetModel::DatasheetModel(const Figures& f, const OutputStage& o, std::uint64_t seed)
    : figures_(f), output_(o), rng_(seed) {
  require(std::isfinite(f.range_near_mm) && std::isfinite(f.range_far_mm) && f.range_near_mm >= 0.0 &&
              f.range_near_mm < f.range_far_mm,
          "measuring range: need 0 <= range_near_mm < range_far_mm, got " + std::to_string(f.range_near_mm) + " .. " +
              std::to_string(f.range_far_mm));
  require(f.resolution_mm >= 0.0, "resolution_mm must be >= 0");
  require(f.noise_std_mm >= 0.0, "noise_std_mm must be >= 0");
  require(f.linearity_mm >= 0.0, "linearity_mm must be >= 0");
  require(f.response_time_ms >= 0.0, "response_time_ms must be >= 0");
  require(o.signal_at_far != o.signal_at_near, "output: the signal must change over the range");
  require(o.lsb >= 0.0, "output: quantisation step must be >= 0");
}

double DatasheetModel::linearity_error_mm(double d) const noexcept {
  // One full sine over the range: zero at both ends and in the middle, extremes of +-amplitude
  // at a quarter and three quarters. Smooth, so a calibration could remove it.
  const double u = (d - figures_.range_near_mm) / (figures_.range_far_mm - figures_.range_near_mm);
  return figures_.linearity_mm * std::sin(2.0 * std::numbers::pi * u);
}

double DatasheetModel::signal_from_mm(double d) const noexcept {
  const double u = (d - figures_.range_near_mm) / (figures_.range_far_mm - figures_.range_near_mm);
  return output_.signal_at_near + u * (output_.signal_at_far - output_.signal_at_near);
}

double DatasheetModel::mm_from_signal(double s) const noexcept {
  const double u = (s - output_.signal_at_near) / (output_.signal_at_far - output_.signal_at_near);
  return figures_.range_near_mm + u * (figures_.range_far_mm - figures_.range_near_mm);
}

double DatasheetModel::quantise(double value, double step) const noexcept {
  return step > 0.0 ? std::round(value / step) * step : value;
}

double DatasheetModel::output_lsb_mm() const noexcept {
  return output_.lsb *
         std::abs((figures_.range_far_mm - figures_.range_near_mm) / (output_.signal_at_far - output_.signal_at_near));
}

double DatasheetModel::variance_mm2() const noexcept {
  const double r = figures_.resolution_mm;
  const double q = output_lsb_mm();
  return figures_.noise_std_mm * figures_.noise_std_mm + (r * r + q * q) / 12.0;
}

double DatasheetModel::response_alpha(sdk::TimeNs dt_ns) const noexcept {
  if (figures_.response_time_ms <= 0.0) return 1.0;
  const double dt_ms = static_cast<double>(dt_ns) * 1e-6;
  return 1.0 - std::exp(-dt_ms / figures_.response_time_ms);
}

sdk::Validity DatasheetModel::decode(double signal) const noexcept {
  for (const auto& c : output_.codes)
    if (c.code >= 0 && signal == static_cast<double>(c.code)) return c.status;
  if (signal <= output_.below_threshold) return sdk::Validity::below_range;
  if (signal >= output_.above_threshold) return sdk::Validity::above_range;
  return sdk::Validity::valid;
}

ModelReading DatasheetModel::decode_signal(double signal) const noexcept {
  ModelReading r;
  r.signal = signal;
  if (!std::isfinite(signal)) return r;  // no_signal
  r.status = decode(signal);
  if (r.status == sdk::Validity::valid) {
    r.distance_mm = mm_from_signal(signal);
    r.variance_mm2 = variance_mm2();
  }
  return r;
}

ModelReading DatasheetModel::step(double true_mm, sdk::TimeNs dt_ns) noexcept {
  ModelReading r;
  // What the device drives onto its output.
  double signal = 0.0;
  if (!std::isfinite(true_mm) || true_mm > figures_.range_far_mm) {
    signal = output_.above_level;
    settled_ = false;  // a target that comes back starts a fresh response
  } else if (true_mm < figures_.range_near_mm) {
    signal = output_.below_level;
    settled_ = false;
  } else {
    if (!settled_ || dt_ns <= 0) {
      filtered_mm_ = true_mm;
      settled_ = true;
    } else {
      filtered_mm_ += response_alpha(dt_ns) * (true_mm - filtered_mm_);
    }
    double measured = filtered_mm_ + linearity_error_mm(filtered_mm_);
    if (figures_.noise_std_mm > 0.0) measured += figures_.noise_std_mm * normal_(rng_);
    if (figures_.resolution_mm > 0.0)
      measured = figures_.range_near_mm + quantise(measured - figures_.range_near_mm, figures_.resolution_mm);
    signal = signal_from_mm(measured);
    signal = std::fmin(std::fmax(signal, output_.physical_min), output_.physical_max);
  }
  // What the receiver reads.
  signal = quantise(signal, output_.lsb);
  r.signal = signal;
  r.status = decode(signal);
  if (r.status == sdk::Validity::valid) {
    r.distance_mm = mm_from_signal(signal);
    r.variance_mm2 = variance_mm2();
  }
  return r;
}

}  // namespace mint::sensor_model
