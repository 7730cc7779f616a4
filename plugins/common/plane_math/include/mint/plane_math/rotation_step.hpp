#pragma once
// Helpers the compensators share: limiting a rotation increment and tolerance zones.
#include <mint/sdk/params.hpp>
#include <mint/sdk/types.hpp>

#include <array>

namespace mint::plane_math {

// The per-cycle rotation limit to apply: the smaller of the configured one and the robot's
// announced one (robot_max_rad <= 0 means "none announced").
double effective_step_limit(double configured_max_rad, double robot_max_rad);

// Scales `v` (a rotation vector) down so that its norm is at most `max_norm`, keeping its
// direction. A non-positive `max_norm` gives zero.
sdk::Vec3 saturate_norm(const sdk::Vec3& v, double max_norm);

// Zeroes the x and y components of `increment` whose `tested` component lies inside the
// per-axis tolerance |tested_i| <= deadband_i (deadband <= 0: no zone on that axis).
void apply_deadband_xy(const sdk::Vec3& tested, double deadband_x_rad, double deadband_y_rad, sdk::Vec3& increment);

// Reads the required `max_step_deg` (> 0) as radians per cycle.
double read_max_step_rad(const sdk::Params& params);

// Reads `deadband_deg: [x, y]` (each >= 0; [0, 0] = no tolerance zone) as radians. The key is
// read without a fallback: its default comes from the compensator's schema (ParamSpec).
std::array<double, 2> read_deadband_rad(const sdk::Params& params);

// All three components finite.
bool all_finite(const sdk::Vec3& v);

}  // namespace mint::plane_math
