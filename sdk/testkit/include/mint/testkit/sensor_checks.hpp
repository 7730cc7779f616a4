#pragma once
// Contract checks for distance-sensor plugins, as plain functions (no GoogleTest).
//
// A sensor is checked against what it declares in spec() (its datasheet), through the sources
// every sensor plugin must handle (`make` gets the YAML of the `source:` parameter):
//  - spec() is sane (0 <= near < far; noise, resolution, linearity, response time >= 0;
//    max_sample_time_us > 0; a declared output stage has a signal span and levels);
//  - a `fixed` true distance: every sample well formed (its time, a status, NaN unless valid);
//    a mid-range target reads valid near the truth; deactivate/activate keeps it working;
//    sample() allocates nothing (with an allocation probe) and returns within
//    max_sample_time_us (asserted only when asked: unit tests record the time);
//  - targets nearer / farther than the range read below_range / above_range (never clamped);
//  - bias and noise, at three distances over `stat_samples` samples each: the mean lies within
//    the declared linearity + half a resolution step + 4.5 standard errors of the truth; the
//    sample standard deviation within [0.7, 1.4] x the declared one, sqrt(noise^2 +
//    resolution^2 / 12), and x the one the samples report (variance_mm2);
//  - the step response through `sim` (the check offers a world of its own as the service
//    sim_world in opt.services): a step of half the span, sampled at a tenth of the declared
//    time constant, passes 63.2 % of the step after [0.7, 1.4] time constants (within one
//    sample when the declared response is immediate);
//  - the output stage through a `fixed` wire signal (`{kind: fixed, signal_<unit>: X}`), when
//    spec() declares one: 25 / 50 / 75 % of the signal span decode to 25 / 50 / 75 % of the range,
//    the declared below- and above-range levels read below_range and above_range.
// A check that cannot run (no probe, no services, no output stage declared) says "not checked"
// and why; it never passes silently.
#include <mint/sdk/sensor.hpp>
#include <mint/sdk/services.hpp>
#include <mint/sdk/sim_world.hpp>
#include <mint/testkit/check.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>
#include <vector>

namespace mint::testkit {

struct SensorContractOptions {
  int samples = 200;                   // samples per check
  int stat_samples = 500;              // samples per distance of the bias and noise check
  sdk::TimeNs period_ns = 12'000'000;  // time between samples
  AllocationProbe allocations{};       // empty: the allocation check is not checked
  // The host's services, into which the step-response check offers its own world as
  // "sim_world" for `source: sim` (LocalHost: &host.services). Null: not checked.
  sdk::Services* services = nullptr;
  bool strict_timing = false;  // true: a sample() slower than the spec fails
};

// Makes a fresh sensor that reads from `source`, the YAML text of its `source:` parameter:
// "{kind: fixed, distance_mm: 120}", "{kind: fixed, signal_mA: 12}" or "sim".
using SensorWithSource = std::function<sdk::Owned<sdk::DistanceSensor>(const std::string& source)>;

// The YAML of the sources the checks use.
inline std::string fixed_distance_source(double distance_mm) {
  return str("{kind: fixed, distance_mm: ", distance_mm, "}");
}
inline std::string fixed_signal_source(const char* unit, double value) {
  return str("{kind: fixed, signal_", unit, ": ", value, "}");
}

// The world of the step-response check: whatever the beam, the target is `distance_mm` away.
class ContractWorld final : public sdk::SimWorld {
 public:
  double distance_mm = sdk::kNaN;
  double cast_beam_mm(const sdk::Beam&) const noexcept override { return distance_mm; }
  sdk::Pose true_flange_in_base() const noexcept override { return sdk::Pose::Identity(); }
  sdk::Pose plane_in_base() const noexcept override { return sdk::Pose::Identity(); }
  sdk::TimeNs sim_time_ns() const noexcept override { return 0; }
};

namespace detail {

inline sdk::SensorMount contract_mount() {
  return sdk::SensorMount{"contract", sdk::Pose::Identity(), sdk::Pose::Identity()};
}

// Takes n samples; checks the shape of each; returns how many were valid.
inline int sample_well_formed(Check& c, sdk::DistanceSensor& s, sdk::TimeNs& now, int n, sdk::TimeNs period,
                              sdk::Validity* last_status = nullptr, double* last_distance = nullptr) {
  int valid = 0;
  for (int i = 0; i < n; ++i) {
    now += period;
    sdk::DistanceSample out;
    const sdk::Result r = s.sample(now, out);
    bool ok = c.expect(r != sdk::Result::plugin_threw, "sample() threw");
    ok = c.expect(out.stamp_ns == now,
                  str("a sample carries the time it was taken: stamp ", out.stamp_ns, " ns at ", now, " ns")) &&
         ok;
    if (out.valid()) {
      ++valid;
      ok = c.expect(std::isfinite(out.distance_mm), "a valid sample has a finite distance") && ok;
    } else {
      ok = c.expect(std::isnan(out.distance_mm), str("status ", sdk::to_string(out.status), " but distance ",
                                                     out.distance_mm, ": an invalid sample's distance must be NaN")) &&
           ok;
    }
    if (last_status) *last_status = out.status;
    if (last_distance) *last_distance = out.distance_mm;
    if (!ok) break;  // one bad sample says it; do not repeat it 200 times
  }
  return valid;
}

inline sdk::Owned<sdk::DistanceSensor> make_or_fail(Check& c, const SensorWithSource& make, const std::string& source) {
  try {
    auto s = make(source);
    c.expect(static_cast<bool>(s), str("the factory made no sensor with source ", source));
    return s;
  } catch (const std::exception& e) {
    c.expect(false, str("creating the sensor with source ", source, " failed: ", e.what()));
  }
  return sdk::Owned<sdk::DistanceSensor>(nullptr, sdk::PluginDeleter{});
}

inline bool mount_and_activate(Check& c, sdk::DistanceSensor& s) {
  const sdk::Result m = s.mount(contract_mount());
  const bool mounted = c.expect(sdk::succeeded(m), str("mount() returned ", sdk::to_string(m)));
  const sdk::Result a = s.activate();
  return c.expect(a == sdk::Result::ok, str("activate() returned ", sdk::to_string(a))) && mounted;
}

// A fresh sensor, mounted and active, reading `source`; null (and the check failed) otherwise.
inline sdk::Owned<sdk::DistanceSensor> ready(Check& c, const SensorWithSource& make, const std::string& source) {
  auto s = make_or_fail(c, make, source);
  if (s && !mount_and_activate(c, *s)) s.reset();
  return s;
}

inline void check_spec(Check& c, const sdk::SensorSpec& spec) {
  c.expect(std::isfinite(spec.range_near_mm) && std::isfinite(spec.range_far_mm), "range not finite");
  c.expect(spec.range_near_mm >= 0.0, str("range_near_mm ", spec.range_near_mm, " < 0"));
  c.expect(spec.range_near_mm < spec.range_far_mm,
           str("the range needs near < far, got ", spec.range_near_mm, " .. ", spec.range_far_mm, " mm"));
  c.expect(spec.noise_std_mm >= 0.0, str("noise_std_mm ", spec.noise_std_mm, " < 0"));
  c.expect(spec.resolution_mm >= 0.0, str("resolution_mm ", spec.resolution_mm, " < 0"));
  c.expect(spec.linearity_mm >= 0.0, str("linearity_mm ", spec.linearity_mm, " < 0"));
  c.expect(spec.response_time_ms >= 0.0, str("response_time_ms ", spec.response_time_ms, " < 0"));
  c.expect(spec.max_sample_time_us > 0.0, str("max_sample_time_us ", spec.max_sample_time_us, " <= 0"));
  if (spec.signal_unit && *spec.signal_unit) {
    c.expect(std::isfinite(spec.signal_at_near) && std::isfinite(spec.signal_at_far) &&
                 spec.signal_at_near != spec.signal_at_far,
             str("output stage in ", spec.signal_unit, ": signal_at_near ", spec.signal_at_near, " and signal_at_far ",
                 spec.signal_at_far, " must be finite and differ"));
    c.expect(std::isfinite(spec.signal_below_range) && std::isfinite(spec.signal_above_range),
             "output stage: signal_below_range and signal_above_range must be given");
  }
}

struct Moments {
  int valid = 0;
  double mean = sdk::kNaN;
  double std = sdk::kNaN;           // sample standard deviation
  double reported_std = sdk::kNaN;  // sqrt of the mean reported variance_mm2; NaN: none reported
};

inline Moments moments(sdk::DistanceSensor& s, int n, sdk::TimeNs period) {
  Moments m;
  double sum = 0.0, sum2 = 0.0, var_sum = 0.0;
  int var_count = 0;
  sdk::TimeNs now = 0;
  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    now += period;
    sdk::DistanceSample out;
    (void)s.sample(now, out);
    if (!out.valid() || !std::isfinite(out.distance_mm)) continue;
    values.push_back(out.distance_mm);
    sum += out.distance_mm;
    if (std::isfinite(out.variance_mm2)) {
      var_sum += out.variance_mm2;
      ++var_count;
    }
  }
  m.valid = static_cast<int>(values.size());
  if (m.valid < 2) return m;
  m.mean = sum / m.valid;
  for (const double v : values) sum2 += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(sum2 / (m.valid - 1));
  if (var_count > 0) m.reported_std = std::sqrt(var_sum / var_count);
  return m;
}

// True when `ratio` of an observed to an expected standard deviation is plausible.
inline bool plausible_std_ratio(double observed, double expected) {
  if (!(expected > 0.0)) return observed <= 1e-9;
  const double r = observed / expected;
  return r >= 0.7 && r <= 1.4;
}

inline void check_bias_and_noise(CheckReport& report, const SensorWithSource& make, const sdk::SensorSpec& spec,
                                 const SensorContractOptions& opt) {
  Check c(report, "bias and noise match spec() at 10, 50 and 90 % of the range");
  const double span = spec.range_far_mm - spec.range_near_mm;
  const double declared_std =
      std::sqrt(spec.noise_std_mm * spec.noise_std_mm + spec.resolution_mm * spec.resolution_mm / 12.0);
  std::string figures;
  for (const double f : {0.1, 0.5, 0.9}) {
    const double d = spec.range_near_mm + f * span;
    auto s = ready(c, make, fixed_distance_source(d));
    if (!s) return;
    const Moments m = moments(*s, opt.stat_samples, opt.period_ns);
    if (!c.expect(m.valid == opt.stat_samples,
                  str(m.valid, " of ", opt.stat_samples, " samples valid at ", d, " mm: all must be")))
      return;
    const double bias = m.mean - d;
    const double bias_bound =
        spec.linearity_mm + 0.5 * spec.resolution_mm + 4.5 * std::fmax(m.std, declared_std) / std::sqrt(m.valid);
    c.expect(std::abs(bias) <= bias_bound,
             str("at ", d, " mm the mean reading is off by ", bias, " mm; spec() allows ", bias_bound,
                 " mm (linearity ", spec.linearity_mm, " + half a resolution step + 4.5 standard errors)"));
    c.expect(plausible_std_ratio(m.std, declared_std),
             str("at ", d, " mm the readings scatter by ", m.std, " mm (1 sigma over ", m.valid,
                 " samples); spec() declares ", declared_std, " mm (noise ", spec.noise_std_mm, ", resolution ",
                 spec.resolution_mm, "): the ratio must lie in [0.7, 1.4]"));
    if (std::isfinite(m.reported_std))
      c.expect(plausible_std_ratio(m.std, m.reported_std),
               str("at ", d, " mm the readings scatter by ", m.std, " mm but the samples report ", m.reported_std,
                   " mm (sqrt of variance_mm2): the ratio must lie in [0.7, 1.4]"));
    figures += str(figures.empty() ? "" : "; ", d, " mm: bias ", bias, ", sigma ", m.std);
  }
  c.note(figures + str(" (declared sigma ", declared_std, " mm, ", opt.stat_samples, " samples each)"));
}

inline void check_step_response(CheckReport& report, const SensorWithSource& make, const sdk::SensorSpec& spec,
                                const SensorContractOptions& opt) {
  Check c(report, "a step through `source: sim` follows spec().response_time_ms");
  static ContractWorld world;  // outlives every sensor made with it (services cannot forget one)
  if (!opt.services) return c.not_checked("no services given (SensorContractOptions::services)");
  sdk::SimWorld* present = opt.services->find<sdk::SimWorld>();
  if (present && present != &world)
    return c.not_checked("another sim_world is registered in the services; the check needs its own");
  if (!present) opt.services->add(sdk::SimWorld::kServiceName, &world);

  const double span = spec.range_far_mm - spec.range_near_mm;
  const double from = spec.range_near_mm + 0.25 * span, to = spec.range_near_mm + 0.75 * span;
  world.distance_mm = from;
  auto s = ready(c, make, "sim");
  if (!s) return;
  const double tau_s = spec.response_time_ms * 1e-3;
  const auto dt = static_cast<sdk::TimeNs>(tau_s > 0.0 ? std::fmax(tau_s / 10.0, 1e-6) * 1e9 : 1e6);
  const double dt_ms = static_cast<double>(dt) * 1e-6;
  sdk::TimeNs now = 0;
  sdk::DistanceSample out;
  for (int i = 0; i < 20; ++i) (void)s->sample(now += dt, out);  // settled at `from`
  const double settled = out.distance_mm;
  world.distance_mm = to;
  const sdk::TimeNs step_at = now;
  const double threshold = from + (1.0 - std::exp(-1.0)) * (to - from);
  double crossed_s = sdk::kNaN;
  for (int i = 0; i < 100 && std::isnan(crossed_s); ++i) {
    (void)s->sample(now += dt, out);
    if (out.valid() && out.distance_mm >= threshold) crossed_s = static_cast<double>(now - step_at) * 1e-9;
  }
  world.distance_mm = sdk::kNaN;
  s.reset();
  if (!c.expect(std::isfinite(settled), str("no valid reading at ", from, " mm through source: sim"))) return;
  if (!c.expect(std::isfinite(crossed_s),
                str("a step from ", from, " to ", to, " mm did not reach 63.2 % within ", 100.0 * dt_ms,
                    " ms (declared response time ", spec.response_time_ms, " ms)")))
    return;
  if (tau_s > 0.0) {
    c.expect(crossed_s >= 0.7 * tau_s - 1e-12 && crossed_s <= 1.4 * tau_s + static_cast<double>(dt) * 1e-9,
             str("63.2 % of a step after ", crossed_s * 1e3, " ms; spec() declares a time constant of ",
                 spec.response_time_ms, " ms (allowed 0.7 .. 1.4 of it, sampled every ", dt_ms, " ms)"));
  } else {
    c.expect(crossed_s <= static_cast<double>(dt) * 1e-9 + 1e-12,
             str("63.2 % of a step after ", crossed_s * 1e3, " ms; spec() declares an immediate response"));
  }
  c.note(str("63.2 % after ", crossed_s * 1e3, " ms, declared time constant ", spec.response_time_ms, " ms"));
}

inline void check_output_stage(CheckReport& report, const SensorWithSource& make, const sdk::SensorSpec& spec) {
  Check c(report, "wire signals decode through the declared output stage");
  if (!spec.signal_unit || !*spec.signal_unit)
    return c.not_checked("spec() declares no output stage (signal_unit): the device is read as distances only");
  const double span = spec.range_far_mm - spec.range_near_mm;
  const double tol = spec.resolution_mm + 1e-6 * span;
  for (const double f : {0.25, 0.5, 0.75}) {
    const double signal = spec.signal_at_near + f * (spec.signal_at_far - spec.signal_at_near);
    const double expected = spec.range_near_mm + f * span;
    auto s = ready(c, make, fixed_signal_source(spec.signal_unit, signal));
    if (!s) return;
    sdk::TimeNs now = 0;
    sdk::Validity st = sdk::Validity::no_signal;
    double d = sdk::kNaN;
    (void)sample_well_formed(c, *s, now, 2, 12'000'000, &st, &d);
    c.expect(st == sdk::Validity::valid && std::abs(d - expected) <= tol,
             str(signal, " ", spec.signal_unit, " read as ", d, " mm (", sdk::to_string(st), "); the declared stage (",
                 spec.signal_at_near, " .. ", spec.signal_at_far, " ", spec.signal_unit, " over ", spec.range_near_mm,
                 " .. ", spec.range_far_mm, " mm) says ", expected, " mm"));
  }
  auto level = [&](double signal, sdk::Validity expected) {
    auto s = ready(c, make, fixed_signal_source(spec.signal_unit, signal));
    if (!s) return;
    sdk::TimeNs now = 0;
    sdk::Validity st = sdk::Validity::valid;
    (void)sample_well_formed(c, *s, now, 2, 12'000'000, &st);
    c.expect(st == expected, str(signal, " ", spec.signal_unit, " read as ", sdk::to_string(st), ", expected ",
                                 sdk::to_string(expected)));
  };
  level(spec.signal_below_range, sdk::Validity::below_range);
  level(spec.signal_above_range, sdk::Validity::above_range);
}

}  // namespace detail

inline CheckReport sensor_checks(const SensorWithSource& make, const SensorContractOptions& opt = {}) {
  using namespace mint::sdk;
  CheckReport report;
  SensorSpec spec;
  {
    Check c(report, "spec() is sane");
    auto probe = detail::make_or_fail(c, make, fixed_distance_source(1.0));
    if (!probe) return report;
    spec = probe->spec();
    detail::check_spec(c, spec);
    if (!c.ok()) return report;
    c.note(str("range ", spec.range_near_mm, " .. ", spec.range_far_mm, " mm, noise ", spec.noise_std_mm,
               " mm, response ", spec.response_time_ms, " ms, max sample time ", spec.max_sample_time_us, " us"));
  }
  const double span = spec.range_far_mm - spec.range_near_mm;
  const double mid = spec.range_near_mm + 0.5 * span;
  const double tol = 8.0 * spec.noise_std_mm + 2.0 * spec.resolution_mm + spec.linearity_mm + 1e-9 * span;

  Owned<DistanceSensor> s(nullptr, PluginDeleter{});
  TimeNs now = 0;
  {
    Check c(report, "a mid-range target reads valid, near the truth, with status and time");
    s = detail::ready(c, make, fixed_distance_source(mid));
    if (!s) return report;
    double d = kNaN;
    Validity st = Validity::no_signal;
    const int valid = detail::sample_well_formed(c, *s, now, opt.samples, opt.period_ns, &st, &d);
    c.expect(valid == opt.samples,
             str(valid, " of ", opt.samples, " samples valid at ", mid, " mm (mid-range): all must be"));
    const std::string read = str("read ", d, " mm for a true ", mid, " mm (tolerance ", tol, " mm)");
    if (st == Validity::valid && c.expect(std::abs(d - mid) <= tol, read)) c.note(read);
  }
  {
    Check c(report, "survives deactivate / activate");
    const Result r1 = s->deactivate();
    const Result r2 = s->activate();
    c.expect(r1 == Result::ok, str("deactivate() returned ", to_string(r1)));
    c.expect(r2 == Result::ok, str("activate() again returned ", to_string(r2)));
    const int n = opt.samples / 4 + 1;
    const int again = detail::sample_well_formed(c, *s, now, n, opt.period_ns);
    const std::string figure = str(again, " of ", n, " samples valid after deactivate/activate");
    if (c.expect(again == n, figure)) c.note(figure);
  }
  {
    Check c(report, "sample() does not allocate");
    if (!opt.allocations.enabled()) {
      c.not_checked(kNoAllocationCounter);
    } else {
      DistanceSample out;
      opt.allocations.start();
      for (int i = 0; i < opt.samples; ++i) {
        now += opt.period_ns;
        (void)s->sample(now, out);
      }
      const std::uint64_t n = opt.allocations.stop();
      const std::string figure = str("sample() allocated ", n, " times in ", opt.samples, " calls");
      if (c.expect(n == 0, figure)) c.note(figure);
    }
  }
  {
    Check c(report, "sample() returns within spec().max_sample_time_us");
    double worst_us = 0.0;
    DistanceSample out;
    for (int i = 0; i < opt.samples; ++i) {
      now += opt.period_ns;
      const auto t0 = std::chrono::steady_clock::now();
      (void)s->sample(now, out);
      const auto t1 = std::chrono::steady_clock::now();
      worst_us = std::fmax(worst_us, std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    const std::string figure =
        str("worst ", worst_us, " us in ", opt.samples, " calls, spec ", spec.max_sample_time_us, " us");
    if (opt.strict_timing) {
      if (c.expect(worst_us <= spec.max_sample_time_us, figure)) c.note(figure);
    } else {
      c.note(figure + (worst_us > spec.max_sample_time_us ? " (over; timing not asserted here)" : ""));
    }
  }
  s.reset();
  auto out_of_range = [&](const char* name, double distance, Validity expected) {
    Check c(report, name);
    auto t = detail::ready(c, make, fixed_distance_source(distance));
    if (!t) return;
    TimeNs at = 0;
    Validity st = Validity::valid;
    const int valid = detail::sample_well_formed(c, *t, at, opt.samples / 4 + 1, opt.period_ns, &st);
    c.expect(valid == 0, str(valid, " valid samples for a target at ", distance, " mm: never valid out of range"));
    if (c.expect(st == expected,
                 str("status ", to_string(st), " at ", distance, " mm, expected ", to_string(expected))))
      c.note(str("status ", to_string(st), " at ", distance, " mm (range ", spec.range_near_mm, " .. ",
                 spec.range_far_mm, " mm)"));
  };
  out_of_range("a target nearer than the range reads below_range", spec.range_near_mm * 0.5, Validity::below_range);
  out_of_range("a target farther than the range reads above_range", spec.range_far_mm + 0.5 * span + 1.0,
               Validity::above_range);
  detail::check_bias_and_noise(report, make, spec, opt);
  detail::check_step_response(report, make, spec, opt);
  detail::check_output_stage(report, make, spec);
  return report;
}

}  // namespace mint::testkit
