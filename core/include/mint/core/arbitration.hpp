#pragma once
// Arbitration of degrees of freedom between modules (docs/architecture.md, "Several modules").
//
// Each module claims the DOFs it commands, named in its own pivot frame (ModuleOutput::pivot).
// At configuration the core refuses two modules claiming the same DOF; every cycle it expresses
// each module's increment in that module's pivot frame and removes the components outside its
// claims before composing the increments.
#include <mint/core/config.hpp>
#include <mint/sdk/module.hpp>
#include <mint/sdk/types.hpp>

#include <optional>
#include <span>
#include <string>

namespace mint::core {

// "rx, ry"; "none" for the empty set, "all" for all six.
std::string to_string(sdk::DofSet s);

// A module entry's `claims:`: a list of x, y, z, rx, ry, rz ([] = none) or the word `all`.
// Absent: nullopt (the module's own declaration applies). Throws sdk::ConfigError, located.
std::optional<sdk::DofSet> read_claims(const sdk::Params& entry);

// Refuses the configuration when two modules claim the same DOF: the error names the second
// module's `claims:` key (or its `plugin:` key when the claims are the module's own), the DOF
// and the first module. `claims[i]` belongs to `modules[i]`.
void check_claims(std::span<const PluginEntry> modules, std::span<const sdk::DofSet> claims);

// What was removed from one increment.
struct Masked {
  sdk::DofSet removed;        // components above the threshold that were outside the claims
  double translation_mm = 0;  // norm of the removed translation (pivot frame)
  double rotation_rad = 0;    // norm of the removed rotation-vector components (pivot frame)
};

// Below these a removed component is rounding, not motion: removed, but not counted.
inline constexpr double kMaskCountMm = 1e-9;
inline constexpr double kMaskCountRad = 1e-9;

// Keeps the components of `delta` (flange frame) inside `claims`, as named in the pivot frame
// `pivot` (F_H_P): delta_P = P^-1 * delta * P, whose translation and rotation vector are masked
// component by component, then delta = P * delta_P' * P^-1. With all six claimed, `delta` is left
// as it is. No allocation.
Masked mask_to_claims(sdk::Pose& delta, const sdk::Pose& pivot, sdk::DofSet claims) noexcept;

}  // namespace mint::core
