#pragma once
// Contract checks for filter plugins, as plain functions (no GoogleTest). Pass a freshly
// created filter configured not to coast (the SDK default: invalid in, invalid out). It checks
// lifecycle errors, that a steady signal comes out steady and valid, and that invalid or garbage
// input never comes out as a valid value.
#include <mint/sdk/filter.hpp>
#include <mint/testkit/check.hpp>

#include <array>
#include <cmath>
#include <cstdint>

namespace mint::testkit {

inline sdk::DistanceSample valid_sample(double mm, double variance_mm2, sdk::TimeNs t) {
  return sdk::DistanceSample{mm, variance_mm2, t, sdk::Validity::valid};
}

inline CheckReport filter_checks(sdk::Filter& f, double period_s = 0.012,
                                 CountAllocations count_allocations = nullptr) {
  CheckReport report;
  constexpr std::size_t kChannels = 3;
  std::array<sdk::DistanceSample, kChannels> in{}, out{};
  const std::array<double, kChannels> level{40.0, 55.5, 61.25};
  const double variance = 1e-4;
  const auto period_ns = static_cast<sdk::TimeNs>(period_s * 1e9);
  {
    Check c(report, "update() before prepare() fails and outputs nothing valid");
    for (std::size_t i = 0; i < kChannels; ++i) in[i] = valid_sample(level[i], variance, 0);
    c.expect(sdk::failed(f.update(in, out)), "update() succeeded");
    for (const auto& o : out) c.expect(!o.valid(), "an output is valid");
  }
  {
    Check c(report, "prepare() refuses 0 channels, more than kMaxSensors, and a bad period");
    c.expect(sdk::failed(f.prepare(0, period_s)), "0 channels accepted");
    c.expect(sdk::failed(f.prepare(sdk::kMaxSensors + 1, period_s)), "kMaxSensors + 1 channels accepted");
    c.expect(sdk::failed(f.prepare(kChannels, 0.0)), "period 0 accepted");
    c.expect(sdk::failed(f.prepare(kChannels, sdk::kNaN)), "period NaN accepted");
  }
  {
    Check c(report, "prepare() with 3 channels; spans of the wrong size fail");
    const sdk::Result r = f.prepare(kChannels, period_s);
    if (!c.expect(r == sdk::Result::ok, str("prepare(3, ", period_s, ") returned ", sdk::to_string(r)))) return report;
    std::array<sdk::DistanceSample, kChannels - 1> small{};
    c.expect(sdk::failed(f.update(small, out)), "2 inputs for 3 channels accepted");
    c.expect(sdk::failed(f.update(in, small)), "2 outputs for 3 channels accepted");
  }
  f.reset();
  sdk::TimeNs t = 0;
  auto tick = [&] {
    for (std::size_t i = 0; i < kChannels; ++i)
      if (in[i].valid()) in[i].stamp_ns = t;
    const sdk::Result r = f.update(in, out);
    t += period_ns;
    return r;
  };
  {
    Check c(report, "a steady, noiseless signal comes out valid and equal to it");
    for (std::size_t i = 0; i < kChannels; ++i) in[i] = valid_sample(level[i], variance, 0);
    bool ok = true;
    for (int k = 0; k < 200 && ok; ++k) ok = c.expect(tick() == sdk::Result::ok, str("update() failed at cycle ", k));
    for (std::size_t i = 0; i < kChannels; ++i) {
      c.expect(out[i].valid(), str("channel ", i, " invalid"));
      c.expect(std::abs(out[i].distance_mm - level[i]) <= 1e-6,
               str("channel ", i, ": ", out[i].distance_mm, " for ", level[i]));
      c.expect(std::isfinite(out[i].variance_mm2), str("channel ", i, ": variance not finite"));
      c.expect(out[i].stamp_ns == in[i].stamp_ns, str("channel ", i, ": stamp not passed through"));
    }
  }
  {
    Check c(report, "invalid input never comes out valid; the other channels stay valid; it recovers");
    in[1] = sdk::DistanceSample{sdk::kNaN, sdk::kNaN, t, sdk::Validity::no_signal};
    c.expect(sdk::succeeded(tick()), "update() failed with one invalid sample");
    c.expect(!out[1].valid() && std::isnan(out[1].distance_mm), "an invalid sample came out valid or with a distance");
    c.expect(out[0].valid() && out[2].valid(), "the other channels went invalid");
    in[1] = sdk::DistanceSample{sdk::kNaN, variance, t, sdk::Validity::valid};
    tick();
    c.expect(!out[1].valid(), "a 'valid' sample with a NaN distance came out valid");
    in[1] = valid_sample(level[1], variance, t);
    for (int k = 0; k < 200; ++k) tick();
    c.expect(out[1].valid() && std::abs(out[1].distance_mm - level[1]) <= 1e-6, "the channel did not recover");
  }
  {
    Check c(report, "update() does not allocate (valid and invalid samples)");
    if (!count_allocations) {
      c.not_checked(kNoAllocationCounter);
    } else {
      struct Call {
        sdk::Filter* f;
        std::array<sdk::DistanceSample, kChannels>* in;
        std::array<sdk::DistanceSample, kChannels>* out;
      } call{&f, &in, &out};
      const std::uint64_t n_alloc = count_allocations(
          [](void* p) {
            auto* k = static_cast<Call*>(p);
            for (int i = 0; i < 100; ++i) {
              (*k->in)[2].status = i % 3 ? sdk::Validity::valid : sdk::Validity::no_signal;
              k->f->update(*k->in, *k->out);
            }
            (*k->in)[2].status = sdk::Validity::valid;
          },
          &call);
      c.expect(n_alloc == 0, str(n_alloc, " allocations in 100 calls"));
    }
  }
  {
    Check c(report, "after reset() the filter starts again and outputs valid values");
    f.reset();
    for (std::size_t i = 0; i < kChannels; ++i) in[i] = valid_sample(level[i] + 1.0, variance, t);
    for (int k = 0; k < 200; ++k) tick();
    for (std::size_t i = 0; i < kChannels; ++i)
      c.expect(out[i].valid() && std::abs(out[i].distance_mm - (level[i] + 1.0)) <= 1e-6,
               str("channel ", i, ": ", out[i].distance_mm, " for ", level[i] + 1.0));
  }
  return report;
}

}  // namespace mint::testkit
