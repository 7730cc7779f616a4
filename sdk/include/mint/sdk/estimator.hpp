#pragma once
// Estimator kind: from the beams' geometry and one distance per beam, the plane in the module
// frame S (docs/conventions.md: Eq. 1 tangent, Eq. 4-6 vectorial, least-squares plane fit).
#include <span>

#include <mint/sdk/plugin.hpp>
#include <mint/sdk/types.hpp>

namespace mint::sdk {

class Estimator : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::estimator;

  // The beams in the module frame, in sensor order (S1 first: its spot is the plane origin).
  // Returns degenerate/invalid_input if the layout cannot be used by this estimator; `why` gets
  // a readable reason (may be null).
  Result set_geometry(std::span<const Beam> beams_in_module, std::string* why = nullptr) noexcept {
    try {
      return on_set_geometry(beams_in_module, why);
    } catch (...) {
      return Result::plugin_threw;
    }
  }
  // One distance per beam; all must be finite. Never allocates.
  Result estimate(std::span<const double> distances_mm, PlaneEstimate& out) noexcept {
    try {
      return on_estimate(distances_mm, out);
    } catch (...) {
      out.valid = false;
      return Result::plugin_threw;
    }
  }

 protected:
  virtual Result on_set_geometry(std::span<const Beam> beams_in_module, std::string* why) = 0;
  virtual Result on_estimate(std::span<const double> distances_mm, PlaneEstimate& out) = 0;
};

}  // namespace mint::sdk
