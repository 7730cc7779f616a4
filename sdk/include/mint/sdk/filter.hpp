#pragma once
// Filter kind: smooths a vector of measurements (one per sensor) every cycle.
// Invalid inputs pass through as invalid; a filter never invents a valid value from nothing,
// but may coast for a configured number of cycles if it says so in its schema.
#include <span>

#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

namespace mint::sdk {

class Filter : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::filter;

  // Fixes the number of channels and the cycle period before activate().
  Result prepare(std::size_t channels, double period_s) noexcept {
    try {
      return on_prepare(channels, period_s);
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  // in and out have the prepared size; out may alias nothing in in.
  Result update(std::span<const DistanceSample> in, std::span<DistanceSample> out) noexcept {
    try {
      return on_update(in, out);
    } catch (...) {
      for (auto& o : out) o = DistanceSample{kNaN, kNaN, 0, Validity::fault};
      return Result::plugin_threw;
    }
  }
  void reset() noexcept {
    try {
      on_reset();
    } catch (...) {
    }
  }

 protected:
  virtual Result on_prepare(std::size_t channels, double period_s) = 0;
  virtual Result on_update(std::span<const DistanceSample> in, std::span<DistanceSample> out) = 0;
  virtual void on_reset() = 0;
};

}  // namespace mint::sdk
