// acme_laser: the datasheet model of a (fictitious) ACME triangulation laser, 30..300 mm.
// An example of an out-of-tree sensor plugin: it only uses the installed mint SDK.
#include <mint/sdk/plugin.hpp>
#include <mint/sdk/sensor.hpp>
#include <mint/sdk/sources.hpp>

#include <cmath>
#include <cstdint>
#include <memory>

namespace acme {

using namespace mint::sdk;

// Datasheet figures (README.md).
constexpr double kRangeNearMm = 30.0;
constexpr double kRangeFarMm = 300.0;
constexpr double kResolutionMm = 0.005;
constexpr double kResponseTimeMs = 1.0;

class AcmeLaser final : public DistanceSensor {
 public:
  static constexpr ParamSpec kParams[] = {
      {"source", ParamType::any, true, "", nullptr,
       "raw distance: sim | {kind: fixed, distance_mm} | {kind: replay, file, column}"},
      {"noise_std_mm", ParamType::number, false, "mm", "0.01",
       "repeatability, one standard deviation (the datasheet's)", 0.0, 10.0},
  };

  explicit AcmeLaser(const CreateContext& ctx)
      : source_(make_source(ctx.params.child("source"), ctx)),
        noise_std_mm_(ctx.params.number("noise_std_mm")),
        state_(ctx.seed | 1u) {}

  SensorSpec spec() const noexcept override {
    SensorSpec s;
    s.range_near_mm = kRangeNearMm;
    s.range_far_mm = kRangeFarMm;
    s.resolution_mm = kResolutionMm;
    s.noise_std_mm = noise_std_mm_;
    s.response_time_ms = kResponseTimeMs;
    s.max_sample_time_us = 50.0;
    return s;
  }

 protected:
  Result on_mount(const SensorMount& m) override { return source_->mount(m); }

  Result on_sample(TimeNs now_ns, DistanceSample& out) override {
    out = DistanceSample{kNaN, kNaN, now_ns, Validity::no_signal};
    SourceReading r;
    if (failed(source_->read(now_ns, r))) return Result::no_data;
    if (std::isnan(r.distance_mm)) {  // no target along the beam
      out.status = Validity::above_range;
      return Result::out_of_range;
    }
    if (r.distance_mm < kRangeNearMm || r.distance_mm > kRangeFarMm) {
      out.status = r.distance_mm < kRangeNearMm ? Validity::below_range : Validity::above_range;
      return Result::out_of_range;
    }
    double d = r.distance_mm;
    if (r.is_model_input) d = std::round((d + noise_std_mm_ * gaussian()) / kResolutionMm) * kResolutionMm;
    out.distance_mm = d;
    out.variance_mm2 = noise_std_mm_ * noise_std_mm_ + kResolutionMm * kResolutionMm / 12.0;
    out.status = Validity::valid;
    return Result::ok;
  }

 private:
  // xorshift64* and Box-Muller: deterministic per seed, no allocation.
  double uniform() noexcept {
    state_ ^= state_ >> 12;
    state_ ^= state_ << 25;
    state_ ^= state_ >> 27;
    return (static_cast<double>((state_ * 2685821657736338717ull) >> 11) + 0.5) * 0x1.0p-53;
  }
  double gaussian() noexcept { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(6.283185307179586 * uniform()); }

  std::unique_ptr<DistanceSource> source_;
  double noise_std_mm_;
  std::uint64_t state_;
};

}  // namespace acme

MINT_PLUGIN(acme::AcmeLaser, "acme_laser", "0.1.0", "ACME triangulation laser 30..300 mm (example out-of-tree sensor)")
