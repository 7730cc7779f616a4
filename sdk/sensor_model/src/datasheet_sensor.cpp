#include <mint/sensor_model/datasheet_sensor.hpp>

#include <cmath>
#include <stdexcept>

namespace mint::sensor_model {

namespace {

Figures choose_figures(const sdk::Params& p, const DeviceDescription& d, std::string& preset) {
  preset = p.string("preset");
  Figures f;
  if (preset == "datasheet") {
    f = d.datasheet;
  } else if (preset == "paper") {
    f = d.paper.range_far_mm > 0.0 ? d.paper : d.datasheet;  // no paper figures: the datasheet's
  } else {
    p.fail("preset", "expected 'datasheet' or 'paper', got '" + preset + "'");
  }
  f.range_near_mm = p.number_or("range_near_mm", f.range_near_mm);
  f.range_far_mm = p.number_or("range_far_mm", f.range_far_mm);
  f.resolution_mm = p.number_or("resolution_mm", f.resolution_mm);
  f.noise_std_mm = p.number_or("noise_std_mm", f.noise_std_mm);
  f.linearity_mm = p.number_or("linearity_mm", f.linearity_mm);
  f.response_time_ms = p.number_or("response_time_ms", f.response_time_ms);
  if (!(f.range_near_mm < f.range_far_mm))
    p.fail(p.has("range_far_mm") ? "range_far_mm" : "range_near_mm",
           "the measuring range needs range_near_mm < range_far_mm (got " + std::to_string(f.range_near_mm) + " and " +
               std::to_string(f.range_far_mm) + ")");
  return f;
}

OutputStage choose_output(const sdk::Params& p, const DeviceDescription& d, const Figures& f) {
  OutputKind kind = d.default_output;
  if (p.has("output")) {
    const std::string s = p.string("output");
    std::string offered;
    auto offer = [&](bool yes, const char* name) {
      if (yes) offered += (offered.empty() ? "" : ", ") + std::string(name);
    };
    offer(d.supports_voltage, "voltage");
    offer(d.supports_current, "current");
    offer(d.supports_digital, "digital");
    if (s == "voltage" && d.supports_voltage) kind = OutputKind::voltage;
    else if (s == "current" && d.supports_current) kind = OutputKind::current;
    else if (s == "digital" && d.supports_digital) kind = OutputKind::digital;
    else p.fail("output", "the " + std::string(d.model) + " offers " + offered + ", got '" + s + "'");
  }
  const int bits = static_cast<int>(p.integer_or("adc_bits", d.default_adc_bits));
  switch (kind) {
    case OutputKind::voltage: return voltage_0_10(d.rail_tolerance_v, bits);
    case OutputKind::current: return current_4_20_ne43(bits);
    case OutputKind::digital: {
      const DigitalScale scale{d.digital_count_mm, d.digital_max_code, d.digital_zero_code, d.digital_zero_mm,
                               d.digital_codes};
      return digital_output(scale, f.range_near_mm, f.range_far_mm);
    }
  }
  return voltage_0_10(d.rail_tolerance_v, bits);
}

std::string channel_name(std::string_view instance, const char* signal) { return std::string(instance) + "." + signal; }

}  // namespace

DatasheetSensor::DatasheetSensor(const sdk::CreateContext& ctx, const DeviceDescription& device)
    : device_(device), channels_(ctx.channels) {
  const sdk::Params& p = ctx.params;
  const Figures f = choose_figures(p, device, preset_);
  const OutputStage out = choose_output(p, device, f);
  max_sample_time_us_ = p.number_or("max_sample_time_us", device.max_sample_time_us);
  try {
    model_ = std::make_unique<DatasheetModel>(f, out, ctx.seed);
  } catch (const std::invalid_argument& e) {
    p.fail("", e.what());
  }
  source_ = sdk::make_source(p.child("source"), ctx, device.serial_framings);
  // A wire signal must be in the unit of the output this sensor is configured with.
  if (const std::string unit = source_->signal_unit(); !unit.empty() && unit != out.unit)
    p.child("source").fail("signal_range_" + unit, "the source delivers " + unit + " but this " + device.model +
                                                       " is configured with output: " + to_string(out.kind) + " (" +
                                                       out.unit + "); give signal_range_" + out.unit +
                                                       " or change output");
  if (p.has("calibration")) {
    const sdk::Params c = p.child("calibration");
    c.reject_unknown_keys({"offset_mm", "gain"});
    calibration_offset_mm_ = c.number_in("offset_mm", -1e3, 1e3);
    calibration_gain_ = c.number_in("gain", 0.5, 2.0);
  }
  if (p.has("faults")) injector_ = FaultInjector(p.child("faults"), f.range_far_mm);

  ch_raw_ = ctx.channels.add(channel_name(ctx.instance_name, "raw_mm"));
  ch_true_ = ctx.channels.add(channel_name(ctx.instance_name, "true_mm"));
  ch_status_ = ctx.channels.add(channel_name(ctx.instance_name, "status"));
  ch_signal_ = ctx.channels.add(channel_name(ctx.instance_name, "signal_") + out.unit);
}

sdk::SensorSpec DatasheetSensor::spec() const noexcept {
  const Figures& f = model_->figures();
  sdk::SensorSpec s;
  s.range_near_mm = f.range_near_mm;
  s.range_far_mm = f.range_far_mm;
  s.resolution_mm = std::fmax(f.resolution_mm, model_->output_lsb_mm());
  s.noise_std_mm = f.noise_std_mm;
  s.response_time_ms = f.response_time_ms;
  s.max_sample_time_us = max_sample_time_us_;
  s.linearity_mm = f.linearity_mm;
  const OutputStage& out = model_->output();
  s.signal_unit = out.unit;
  s.signal_at_near = out.signal_at_near;
  s.signal_at_far = out.signal_at_far;
  s.signal_below_range = out.below_level;
  s.signal_above_range = out.above_level;
  return s;
}

sdk::Result DatasheetSensor::on_mount(const sdk::SensorMount& m) {
  has_last_ = false;
  model_->reset();
  return source_->mount(m);
}

sdk::Result DatasheetSensor::on_activate() { return source_->start(); }

sdk::Result DatasheetSensor::on_deactivate() {
  source_->stop();
  return sdk::Result::ok;
}

ModelReading DatasheetSensor::measured(double mm) const noexcept {
  const Figures& f = model_->figures();
  ModelReading r;
  if (!std::isfinite(mm) || mm > f.range_far_mm) {
    r.status = sdk::Validity::above_range;  // the device's "no object", or beyond the range
  } else if (mm < f.range_near_mm) {
    r.status = sdk::Validity::below_range;
  } else {
    r.status = sdk::Validity::valid;
    r.distance_mm = mm;
    r.variance_mm2 = model_->variance_mm2();
  }
  return r;
}

sdk::Result DatasheetSensor::on_sample(sdk::TimeNs now_ns, sdk::DistanceSample& out) {
  sdk::SourceReading in;
  const sdk::Result read = source_->read(now_ns, in);
  const sdk::TimeNs dt = has_last_ ? now_ns - last_ns_ : 0;
  last_ns_ = now_ns;
  has_last_ = true;

  out = sdk::DistanceSample{sdk::kNaN, sdk::kNaN, now_ns, sdk::Validity::no_signal};
  double signal = sdk::kNaN;
  bool calibrate = false;
  const bool transport = in.kind == sdk::SourceKind::signal || in.kind == sdk::SourceKind::measured_distance;
  if (in.stale) {
    out.status = sdk::Validity::stale;  // older than the source's max_age_ms: never used
    out.stamp_ns = now_ns - in.age_ns;
  } else if (sdk::failed(read) || (transport && read != sdk::Result::ok)) {
    out.status = sdk::Validity::no_signal;
    model_->reset();
  } else {
    switch (in.kind) {
      case sdk::SourceKind::recorded_distance:
        // A recorded measurement (replay): the device already degraded it; pass it through.
        if (std::isfinite(in.distance_mm)) {
          out.distance_mm = in.distance_mm;
          out.variance_mm2 = model_->variance_mm2();
          out.status = sdk::Validity::valid;
        }
        break;
      case sdk::SourceKind::true_distance: {
        const ModelReading r = model_->step(in.distance_mm, dt);
        out.distance_mm = r.distance_mm;
        out.variance_mm2 = r.variance_mm2;
        out.status = r.status;
        signal = r.signal;
        calibrate = true;
        break;
      }
      case sdk::SourceKind::signal: {
        const ModelReading r = model_->decode_signal(in.signal);
        out.distance_mm = r.distance_mm;
        out.variance_mm2 = r.variance_mm2;
        out.status = r.status;
        signal = in.signal;
        calibrate = true;
        break;
      }
      case sdk::SourceKind::measured_distance: {
        const ModelReading r = measured(in.distance_mm);
        out.distance_mm = r.distance_mm;
        out.variance_mm2 = r.variance_mm2;
        out.status = r.status;
        calibrate = true;
        break;
      }
    }
    // The sample was taken when the transport read it, not now.
    out.stamp_ns = now_ns - in.age_ns;
  }
  if (calibrate && out.status == sdk::Validity::valid) {  // the gauge-block calibration (docs/calibration.md)
    out.distance_mm = calibration_offset_mm_ + calibration_gain_ * out.distance_mm;
    out.variance_mm2 *= calibration_gain_ * calibration_gain_;
  }
  // One range check, the one the modules apply to the spec: a reading delivered outside the
  // measuring range is out of range here too (noise and the linearity error carry a reading at a
  // range end past it, and the output saturates beyond the end, e.g. 20.5 mA).
  const Figures& f = model_->figures();
  if (out.status == sdk::Validity::valid && (out.distance_mm < f.range_near_mm || out.distance_mm > f.range_far_mm)) {
    out.status = out.distance_mm < f.range_near_mm ? sdk::Validity::below_range : sdk::Validity::above_range;
    out.distance_mm = sdk::kNaN;
    out.variance_mm2 = sdk::kNaN;
  }

  sdk::Result result = sdk::Result::error;
  switch (out.status) {
    case sdk::Validity::valid: result = sdk::Result::ok; break;
    case sdk::Validity::below_range:
    case sdk::Validity::above_range: result = sdk::Result::out_of_range; break;
    case sdk::Validity::no_signal:
    case sdk::Validity::stale: result = sdk::Result::no_data; break;
    case sdk::Validity::fault: result = sdk::Result::fault; break;
  }
  if (!injector_.empty()) result = injector_.apply(now_ns, out, result);

  status_counts_[static_cast<std::size_t>(out.status)]++;
  channels_.set(ch_raw_, out.distance_mm);
  channels_.set(ch_true_, in.kind == sdk::SourceKind::true_distance ? in.distance_mm : sdk::kNaN);
  channels_.set(ch_status_, static_cast<double>(static_cast<int>(out.status)));
  channels_.set(ch_signal_, signal);
  return result;
}

void DatasheetSensor::report(sdk::ReportSink& sink) const {
  sink.text("model", device_.model);
  sink.text("preset", preset_);
  sink.text("output", to_string(model_->output().kind));
  for (std::size_t i = 0; i < status_counts_.size(); ++i)
    sink.number(std::string("samples_") + sdk::to_string(static_cast<sdk::Validity>(i)),
                static_cast<double>(status_counts_[i]));
  source_->report(sink);  // a transport's reads, timeouts, reconnects, stale reads
}

}  // namespace mint::sensor_model
