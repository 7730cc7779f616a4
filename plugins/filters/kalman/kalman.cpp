// Kalman filter on the distances, one independent filter per sensor. The distances are where the
// noise is known (each sample carries its sensor model's variance); the angles follow from them.
#include "channel_kalman.hpp"

#include <mint/sdk/filter.hpp>

#include <array>
#include <cmath>
#include <string>

namespace {

using namespace mint;
using kalman::ChannelKalman;
using kalman::Model;

Model parse_model(const sdk::Params& p) {
  return p.choice("model", {"constant_velocity", "constant_position"}) == 0 ? Model::constant_velocity
                                                                            : Model::constant_position;
}

double parse_sigma(const sdk::Params& p, Model model) {
  const char* mine = model == Model::constant_velocity ? "process_noise_mm_per_s2" : "process_noise_mm_per_s";
  const char* other = model == Model::constant_velocity ? "process_noise_mm_per_s" : "process_noise_mm_per_s2";
  if (p.has(other)) p.fail(other, std::string("does not apply to this model; use ") + mine);
  return p.number(mine);
}

class Kalman final : public sdk::Filter {
 public:
  static constexpr sdk::ParamSpec kParams[] = {
      {"model", sdk::ParamType::string, false, "", "constant_velocity",
       "constant_velocity (follows ramps without lag, ~18 % overshoot on a step) or "
       "constant_position (no overshoot, lags ramps)"},
      {"process_noise_mm_per_s2", sdk::ParamType::number, false, "mm/s^2", "100",
       "constant_velocity: std of the distance's acceleration", 1e-6, 1e9},
      {"process_noise_mm_per_s", sdk::ParamType::number, false, "mm/s", "10",
       "constant_position: std of the distance's rate", 1e-6, 1e9},
      {"measurement_variance_mm2", sdk::ParamType::number, false, "mm^2", nullptr,
       "overrides each sample's variance_mm2 (absent: use the sample's)", 1e-18, 1e9},
      {"initial_rate_sigma_mm_per_s", sdk::ParamType::number, false, "mm/s", "100",
       "constant_velocity: std of the rate when a channel starts", 0.0, 1e9},
      {"max_coast_cycles", sdk::ParamType::integer, false, "cycles", "0",
       "invalid samples in a row for which the prediction is output as valid; 0 = never", 0, 1000},
      {"reset_after_invalid_cycles", sdk::ParamType::integer, false, "cycles", "10",
       "invalid samples in a row after which a channel restarts from its next valid sample; "
       "must be >= max_coast_cycles",
       1, 100000},
  };

  explicit Kalman(const sdk::CreateContext& ctx)
      : events_(ctx.events),
        source_(ctx.instance_name),
        model_(parse_model(ctx.params)),
        sigma_(parse_sigma(ctx.params, model_)),
        fixed_variance_mm2_(ctx.params.number_or("measurement_variance_mm2", 0.0)),
        initial_rate_sigma_(ctx.params.number("initial_rate_sigma_mm_per_s")),
        max_coast_(static_cast<int>(ctx.params.integer("max_coast_cycles"))),
        reset_after_(static_cast<int>(ctx.params.integer("reset_after_invalid_cycles"))) {
    if (reset_after_ < max_coast_)
      ctx.params.fail("reset_after_invalid_cycles",
                      "must be at least max_coast_cycles (" + std::to_string(max_coast_) + ")");
  }

 protected:
  sdk::Result on_prepare(std::size_t channels, double period_s) override {
    if (channels == 0 || channels > sdk::kMaxSensors || !(period_s > 0.0) || !std::isfinite(period_s))
      return sdk::Result::invalid_input;
    count_ = channels;
    dt_ = period_s;
    q_ = kalman::process_noise(model_, sigma_, dt_);
    on_reset();
    return sdk::Result::ok;
  }

  sdk::Result on_update(std::span<const sdk::DistanceSample> in, std::span<sdk::DistanceSample> out) override {
    if (count_ == 0) {
      for (auto& o : out) o = invalid_sample(sdk::Validity::fault, 0);
      return sdk::Result::not_configured;
    }
    if (in.size() != count_ || out.size() != count_) {
      for (auto& o : out) o = invalid_sample(sdk::Validity::fault, 0);
      return sdk::Result::invalid_input;
    }
    sdk::Result result = sdk::Result::ok;
    for (std::size_t i = 0; i < count_; ++i)
      if (sdk::failed(update_channel(i, in[i], out[i]))) result = sdk::Result::invalid_input;
    return result;
  }

  void on_reset() override {
    for (auto& c : channels_) c = ChannelState{};
  }

 private:
  struct ChannelState {
    ChannelKalman kf;
    int invalid_run = 0;
    bool variance_missing_reported = false;
  };

  static sdk::DistanceSample invalid_sample(sdk::Validity status, sdk::TimeNs stamp) {
    return sdk::DistanceSample{sdk::kNaN, sdk::kNaN, stamp, status};
  }

  sdk::Result update_channel(std::size_t i, const sdk::DistanceSample& s, sdk::DistanceSample& o) {
    ChannelState& c = channels_[i];
    const bool usable = s.valid() && std::isfinite(s.distance_mm);
    const double r = fixed_variance_mm2_ > 0.0 ? fixed_variance_mm2_ : s.variance_mm2;
    if (c.kf.initialized()) c.kf.predict(model_, dt_, q_);
    if (usable && !(r > 0.0 && std::isfinite(r))) {
      // A valid reading without a noise figure: refuse rather than guess the gain.
      ++c.invalid_run;
      if (c.invalid_run >= reset_after_) c.kf.clear();
      if (!c.variance_missing_reported) {
        events_.post({s.stamp_ns, sdk::EventLevel::error, source_.c_str(),
                      "kalman: sample without variance_mm2 on channel {} (set "
                      "measurement_variance_mm2)",
                      static_cast<double>(i), sdk::kNaN});
        c.variance_missing_reported = true;
      }
      o = invalid_sample(sdk::Validity::fault, s.stamp_ns);
      return sdk::Result::invalid_input;
    }
    if (usable) {
      c.invalid_run = 0;
      if (c.kf.initialized()) c.kf.correct(s.distance_mm, r);
      else c.kf.initialize(s.distance_mm, r, model_ == Model::constant_velocity ? initial_rate_sigma_ : 0.0);
      o = sdk::DistanceSample{c.kf.distance_mm(), c.kf.variance_mm2(), s.stamp_ns, sdk::Validity::valid};
      return sdk::Result::ok;
    }
    ++c.invalid_run;
    const sdk::Validity why = s.valid() ? sdk::Validity::fault : s.status;  // valid but NaN = fault
    if (c.kf.initialized() && c.invalid_run <= max_coast_)
      o = sdk::DistanceSample{c.kf.distance_mm(), c.kf.variance_mm2(), s.stamp_ns, sdk::Validity::valid};
    else o = invalid_sample(why, s.stamp_ns);
    if (c.invalid_run >= reset_after_) c.kf.clear();
    return sdk::Result::ok;
  }

  sdk::EventSink& events_;
  std::string source_;  // owned copy: events keep only the pointer
  Model model_;
  double sigma_;
  double fixed_variance_mm2_;
  double initial_rate_sigma_;
  int max_coast_;
  int reset_after_;
  std::size_t count_ = 0;
  double dt_ = 0.012;
  kalman::ProcessNoise q_{};
  std::array<ChannelState, sdk::kMaxSensors> channels_{};
};

}  // namespace

MINT_PLUGIN(Kalman, "kalman", "1.0.0",
            "per-sensor Kalman filter on the distances (constant velocity or constant position)")
