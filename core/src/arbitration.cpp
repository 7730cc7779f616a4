#include <mint/core/arbitration.hpp>

#include <mint/sdk/geometry.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <string_view>

namespace mint::core {

std::string to_string(sdk::DofSet s) {
  if (s.empty()) return "none";
  if (s.is_all()) return "all";
  std::string out;
  for (int i = 0; i < 6; ++i)
    if (s.has(i)) out += (out.empty() ? "" : ", ") + std::string(sdk::kDofNames[i]);
  return out;
}

std::optional<sdk::DofSet> read_claims(const sdk::Params& entry) {
  if (!entry.has("claims")) return std::nullopt;
  const sdk::Params c = entry.child("claims");
  if (!c.is_list()) {
    if (c.is_scalar() && c.as_string() == "all") return sdk::DofSet::all();
    entry.fail("claims", "expected a list of x, y, z, rx, ry, rz ([] for none) or `all`");
  }
  std::uint8_t bits = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const sdk::Params e = c.at(i);
    const std::string name = e.is_scalar() ? e.as_string() : "";
    int dof = -1;
    for (int k = 0; k < 6; ++k)
      if (name == sdk::kDofNames[k]) dof = k;
    if (dof < 0) e.fail("", "'" + name + "' is not a degree of freedom: expected x, y, z, rx, ry or rz");
    if (bits >> dof & 1u) e.fail("", "'" + name + "' is listed twice");
    bits = static_cast<std::uint8_t>(bits | 1u << dof);
  }
  return sdk::DofSet::from_bits(bits);
}

void check_claims(std::span<const PluginEntry> modules, std::span<const sdk::DofSet> claims) {
  for (std::size_t j = 1; j < modules.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      const sdk::DofSet both = claims[i] & claims[j];
      if (both.empty()) continue;
      const PluginEntry& second = modules[j];
      const bool in_file = second.claims.has_value();
      const std::string whose_first = modules[i].claims ? "its `claims:`" : "its plugin's own claims";
      second.entry.fail(in_file ? "claims" : "plugin", "module '" + second.instance + "' claims " + to_string(both) +
                                                           ", already claimed by module '" + modules[i].instance +
                                                           "' (modules[" + std::to_string(i) + "], " + whose_first +
                                                           ": " + to_string(claims[i]) +
                                                           "); two modules may not command the same degree of freedom: "
                                                           "narrow one of them with `claims:` (docs/configuration.md)");
    }
  }
}

Masked mask_to_claims(sdk::Pose& delta, const sdk::Pose& pivot, sdk::DofSet claims) noexcept {
  Masked m;
  if (claims.is_all()) return m;
  const sdk::Pose p = sdk::rigid(pivot);
  const sdk::Pose in_pivot = p.inverse() * delta * p;
  sdk::Vec3 t = in_pivot.translation();
  const Eigen::AngleAxisd aa(in_pivot.linear());
  sdk::Vec3 r = aa.axis() * aa.angle();
  sdk::Vec3 gone_t = sdk::Vec3::Zero(), gone_r = sdk::Vec3::Zero();
  std::uint8_t removed = 0;
  for (int k = 0; k < 3; ++k) {
    if (!claims.has(k)) {
      gone_t[k] = t[k];
      if (std::abs(t[k]) > kMaskCountMm) removed = static_cast<std::uint8_t>(removed | 1u << k);
      t[k] = 0.0;
    }
    if (!claims.has(3 + k)) {
      gone_r[k] = r[k];
      if (std::abs(r[k]) > kMaskCountRad) removed = static_cast<std::uint8_t>(removed | 1u << (3 + k));
      r[k] = 0.0;
    }
  }
  m.removed = sdk::DofSet::from_bits(removed);
  m.translation_mm = gone_t.norm();
  m.rotation_rad = gone_r.norm();
  if (claims.empty()) {  // exactly nothing, without the round trip's rounding
    delta.setIdentity();
    return m;
  }
  sdk::Pose kept = sdk::Pose::Identity();
  const double angle = r.norm();
  if (angle > 0.0) kept.linear() = Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
  kept.translation() = t;
  delta = sdk::rigid(p * kept * p.inverse());
  return m;
}

}  // namespace mint::core
