// mint estimate: the plane estimate for given raw distances, with the sensors, poses and
// estimator of a configuration's perpendicularity module.
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/sdk/geometry.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>
#include <nlohmann/json.hpp>

#include <charconv>
#include <iostream>

namespace mint::perp_tools {

namespace {

std::vector<double> parse_distances(const std::string& text) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i <= text.size()) {
    const auto comma = text.find(',', i);
    const std::string item = text.substr(i, comma == std::string::npos ? std::string::npos : comma - i);
    double v = 0;
    const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || p != item.data() + item.size() || !std::isfinite(v))
      throw std::runtime_error("--distances: '" + item + "' is not a number (expected e.g. 101.2,99.8,100.4)");
    out.push_back(v);
    if (comma == std::string::npos) break;
    i = comma + 1;
  }
  return out;
}

struct EstimateArgs {
  ConfigOptions cfg;
  std::string distances, estimator, module;
  bool json = false;
};

int run_estimate(const EstimateArgs& a) {
  std::vector<core::Override> overrides;
  return reporting_errors([&]() -> int {
    for (const auto& s : a.cfg.sets) overrides.push_back(core::parse_override(s));
    PerpTools tools(a.cfg.config, overrides, a.module, a.cfg.plugin_dirs);
    const auto d = parse_distances(a.distances);
    const auto& sensors = tools.layout.sensors;
    if (d.size() != sensors.size())
      throw std::runtime_error(
          fmt::format("--distances: {} values for {} sensors ({})", d.size(), sensors.size(), tools.module->instance));
    for (std::size_t i = 0; i < d.size(); ++i) {
      const auto& spec = tools.specs[i];
      if (d[i] < spec.range_near_mm || d[i] > spec.range_far_mm) {
        fmt::print(std::cerr, "mint: error: {}: {} mm is outside the measuring range of {} ({} to {} mm)\n",
                   sensors[i].name, d[i], sensors[i].plugin, spec.range_near_mm, spec.range_far_mm);
        return kExitFailure;
      }
    }
    auto est = tools.make_estimator(a.estimator);
    sdk::PlaneEstimate e;
    const sdk::Result r = est->estimate(d, e);
    const std::string name =
        a.estimator.empty() ? tools.module->params.child("estimator").string("plugin") : a.estimator;
    if (sdk::failed(r) || !e.valid) {
      fmt::print(std::cerr, "mint: error: {}: no plane from these distances ({}{})\n", name, sdk::to_string(r),
                 r == sdk::Result::degenerate ? ": the spots are collinear or a beam does not meet the plane" : "");
      return kExitFailure;
    }
    if (a.json) {
      nlohmann::json j;
      j["estimator"] = name;
      j["origin_mm"] = {e.origin_mm.x(), e.origin_mm.y(), e.origin_mm.z()};
      std::vector<double> R;
      for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) R.push_back(e.R(row, col));
      j["R"] = R;
      j["normal"] = {e.normal.x(), e.normal.y(), e.normal.z()};
      j["theta_rx_deg"] = sdk::rad2deg(e.theta_rx_rad);
      j["theta_ry_deg"] = sdk::rad2deg(e.theta_ry_rad);
      j["quality"] = std::isfinite(e.quality) ? nlohmann::json(e.quality) : nlohmann::json(nullptr);
      j["at"] = tools.layout.drill_point_mm ? "drill_point" : "S1_spot";
      auto finite_or_null = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
      j["theta_rx_std_deg"] = finite_or_null(sdk::rad2deg(e.theta_rx_std_rad));
      j["theta_ry_std_deg"] = finite_or_null(sdk::rad2deg(e.theta_ry_std_rad));
      fmt::print("{}\n", j.dump());
    } else {
      const std::string at = tools.layout.drill_point_mm
                                 ? fmt::format("the drilling point ({}, {}) mm on the surface",
                                               tools.layout.drill_point_mm->x(), tools.layout.drill_point_mm->y())
                                 : std::string("the spot of ") + sensors[0].name;
      fmt::print("estimator:  {}\nat:         {}\norigin_mm:  {:.6f} {:.6f} {:.6f}\nnormal:     {:.9f} {:.9f} {:.9f}\n",
                 name, at, e.origin_mm.x(), e.origin_mm.y(), e.origin_mm.z(), e.normal.x(), e.normal.y(), e.normal.z());
      fmt::print("theta_rx:   {:.6f} deg\ntheta_ry:   {:.6f} deg\nquality:    {}\n", sdk::rad2deg(e.theta_rx_rad),
                 sdk::rad2deg(e.theta_ry_rad), e.quality);
      if (std::isfinite(e.theta_rx_std_rad))
        fmt::print("std:        {:.6f} {:.6f} deg (theta_rx, theta_ry, from the sensors' repeatability)\n",
                   sdk::rad2deg(e.theta_rx_std_rad), sdk::rad2deg(e.theta_ry_std_rad));
    }
    return kExitOk;
  });
}

}  // namespace

void add_estimate_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<EstimateArgs>();
  auto* cmd = app.add_subcommand("estimate", "estimate the plane for given raw distances (perpendicularity module)");
  add_config_options(*cmd, a->cfg);
  cmd->add_option("--distances", a->distances, "raw distances in mm, in sensor order: 101.2,99.8,100.4")->required();
  cmd->add_option("--estimator", a->estimator, "estimator plugin to use instead of the configured one");
  cmd->add_option("--module", a->module, "module instance (default: the first perpendicularity module)");
  cmd->add_flag("--json", a->json, "print one JSON object");
  cmd->callback([&action, a] { action = [a] { return run_estimate(*a); }; });
}

}  // namespace mint::perp_tools
