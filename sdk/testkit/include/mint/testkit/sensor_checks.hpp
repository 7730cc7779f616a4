#pragma once
// Contract checks for distance-sensor plugins, as plain functions (no GoogleTest).
//
// What they check: spec() is sane (0 <= near < far, noise, resolution and response time >= 0,
// max_sample_time_us > 0); mount and activate succeed; every sample carries its time and a
// status, its distance is finite when valid and NaN otherwise, and a valid reading lies near
// the true distance; targets nearer than the range read below_range, farther ones above_range
// (never a clamped distance); deactivate/activate keeps it working; sample() allocates nothing
// (when an allocation probe is given); sample() returns within spec().max_sample_time_us
// (strict only when asked: unit tests record the time, `mint plugin-check` asserts it).
#include <mint/sdk/sensor.hpp>
#include <mint/testkit/check.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <functional>
#include <string>

namespace mint::testkit {

struct SensorContractOptions {
  int samples = 200;                   // samples per check
  sdk::TimeNs period_ns = 12'000'000;  // time between samples
  AllocationProbe allocations{};       // empty: the allocation check is not checked
  // How far a valid reading may lie from the true distance, in units of the sensor's
  // noise_std_mm, plus two resolution steps and this absolute allowance (linearity).
  double tolerance_sigmas = 8.0;
  double tolerance_abs_mm = -1.0;  // < 0: 5 % of the range span
  bool strict_timing = false;      // true: a sample() slower than the spec fails
};

// Makes a fresh sensor whose true distance is `distance_mm` (for example with a fixed source).
using SensorAtDistance = std::function<sdk::Owned<sdk::DistanceSensor>(double distance_mm)>;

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

template <class F>
sdk::Owned<sdk::DistanceSensor> make_or_fail(Check& c, const F& make, double d) {
  try {
    auto s = make(d);
    c.expect(static_cast<bool>(s), str("the factory made no sensor at ", d, " mm"));
    return s;
  } catch (const std::exception& e) {
    c.expect(false, str("creating the sensor at ", d, " mm failed: ", e.what()));
  }
  return sdk::Owned<sdk::DistanceSensor>(nullptr, sdk::PluginDeleter{});
}

inline bool mount_and_activate(Check& c, sdk::DistanceSensor& s) {
  const sdk::Result m = s.mount(contract_mount());
  const bool mounted = c.expect(sdk::succeeded(m), str("mount() returned ", sdk::to_string(m)));
  const sdk::Result a = s.activate();
  return c.expect(a == sdk::Result::ok, str("activate() returned ", sdk::to_string(a))) && mounted;
}

}  // namespace detail

inline CheckReport sensor_checks(const SensorAtDistance& make, const SensorContractOptions& opt = {}) {
  using namespace mint::sdk;
  CheckReport report;
  SensorSpec spec;
  {
    Check c(report, "spec() is sane");
    auto probe = detail::make_or_fail(c, make, 1.0);
    if (!probe) return report;
    spec = probe->spec();
    c.expect(std::isfinite(spec.range_near_mm) && std::isfinite(spec.range_far_mm), "range not finite");
    c.expect(spec.range_near_mm >= 0.0, str("range_near_mm ", spec.range_near_mm, " < 0"));
    c.expect(spec.range_near_mm < spec.range_far_mm,
             str("the range needs near < far, got ", spec.range_near_mm, " .. ", spec.range_far_mm, " mm"));
    c.expect(spec.noise_std_mm >= 0.0, str("noise_std_mm ", spec.noise_std_mm, " < 0"));
    c.expect(spec.resolution_mm >= 0.0, str("resolution_mm ", spec.resolution_mm, " < 0"));
    c.expect(spec.response_time_ms >= 0.0, str("response_time_ms ", spec.response_time_ms, " < 0"));
    c.expect(spec.max_sample_time_us > 0.0, str("max_sample_time_us ", spec.max_sample_time_us, " <= 0"));
    if (!c.ok()) return report;
    c.note(str("range ", spec.range_near_mm, " .. ", spec.range_far_mm, " mm, noise ", spec.noise_std_mm,
               " mm, max sample time ", spec.max_sample_time_us, " us"));
  }
  const double span = spec.range_far_mm - spec.range_near_mm;
  const double mid = spec.range_near_mm + 0.5 * span;
  const double tol = opt.tolerance_sigmas * spec.noise_std_mm + 2.0 * spec.resolution_mm +
                     (opt.tolerance_abs_mm >= 0.0 ? opt.tolerance_abs_mm : 0.05 * span);

  Owned<DistanceSensor> s(nullptr, PluginDeleter{});
  TimeNs now = 0;
  {
    Check c(report, "a mid-range target reads valid, near the truth, with status and time");
    s = detail::make_or_fail(c, make, mid);
    if (!s || !detail::mount_and_activate(c, *s)) return report;
    double d = kNaN;
    Validity st = Validity::no_signal;
    const int valid = detail::sample_well_formed(c, *s, now, opt.samples, opt.period_ns, &st, &d);
    c.expect(valid == opt.samples,
             str(valid, " of ", opt.samples, " samples valid at ", mid, " mm (mid-range): all must be"));
    if (st == Validity::valid)
      c.expect(std::abs(d - mid) <= tol, str("read ", d, " mm for a true ", mid, " mm (tolerance ", tol, " mm)"));
  }
  {
    Check c(report, "survives deactivate / activate");
    const Result r1 = s->deactivate();
    const Result r2 = s->activate();
    c.expect(r1 == Result::ok, str("deactivate() returned ", to_string(r1)));
    c.expect(r2 == Result::ok, str("activate() again returned ", to_string(r2)));
    const int n = opt.samples / 4 + 1;
    const int again = detail::sample_well_formed(c, *s, now, n, opt.period_ns);
    c.expect(again == n, str(again, " of ", n, " samples valid after deactivate/activate"));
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
      c.expect(n == 0, str("sample() allocated ", n, " times in ", opt.samples, " calls"));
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
    if (opt.strict_timing) c.expect(worst_us <= spec.max_sample_time_us, figure);
    else c.note(figure + (worst_us > spec.max_sample_time_us ? " (over; timing not asserted here)" : ""));
  }
  s.reset();
  auto out_of_range = [&](const char* name, double distance, Validity expected) {
    Check c(report, name);
    auto t = detail::make_or_fail(c, make, distance);
    if (!t || !detail::mount_and_activate(c, *t)) return;
    TimeNs at = 0;
    Validity st = Validity::valid;
    const int valid = detail::sample_well_formed(c, *t, at, opt.samples / 4 + 1, opt.period_ns, &st);
    c.expect(valid == 0, str(valid, " valid samples for a target at ", distance, " mm: never valid out of range"));
    c.expect(st == expected, str("status ", to_string(st), " at ", distance, " mm, expected ", to_string(expected)));
  };
  out_of_range("a target nearer than the range reads below_range", spec.range_near_mm * 0.5, Validity::below_range);
  out_of_range("a target farther than the range reads above_range", spec.range_far_mm + 0.5 * span + 1.0,
               Validity::above_range);
  return report;
}

}  // namespace mint::testkit
