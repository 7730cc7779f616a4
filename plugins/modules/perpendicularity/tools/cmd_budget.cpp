// `mint budget`: the error budget of a perpendicularity module's sensor layout (Eq. 2, Eq. 3 and
// a Monte Carlo), from the configured sensors' declared figures.
#include "curvature_budget.hpp"
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/experiment/commands.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <cmath>
#include <iostream>
#include <optional>

namespace mint::perp_tools {

namespace {

struct BudgetArgs {
  ConfigOptions cfg;
  std::string module;
  std::uint64_t samples = experiment::kBudgetSamples;
  std::uint64_t seed = experiment::kBudgetSeed;
  std::optional<double> radius_mm;
  std::string out = "runs/budget";
};

// Eq. 2 and Eq. 3 for a three-sensor layout: the baselines are the beams' spacing across the
// sensors' plane (S's x, y), and the readings those of a plane square to the tool at S1's
// mid-range stand-off, each sensor's own mounting depth taken off.
int eq2_eq3_budget(const PerpTools& tools, const BudgetArgs& a) {
  const auto& s = tools.layout.sensors;
  auto across = [](const sdk::Vec3& v) { return std::hypot(v.x(), v.y()); };
  experiment::BudgetInput in{};
  in.L1_mm = across(s[1].module_T_sensor.translation() - s[0].module_T_sensor.translation());
  in.L2_mm = across(s[2].module_T_sensor.translation() - s[0].module_T_sensor.translation());
  in.dL1_mm = 0.0;
  in.dL2_mm = 0.0;
  const auto& s1 = tools.specs[0];
  const double standoff = s[0].module_T_sensor.translation().z() + 0.5 * (s1.range_near_mm + s1.range_far_mm);
  for (std::size_t i = 0; i < 3; ++i) {
    in.sigma_mm[i] = tools.specs[i].noise_std_mm;
    in.s_mm[i] = standoff - s[i].module_T_sensor.translation().z();
  }
  in.accuracy_basis = "repeatability (1 sigma) declared by the configured sensor models";
  fmt::print("layout of {} in {}: L1 = {:.3f} mm ({} - {}), L2 = {:.3f} mm ({} - {}), across the sensors' plane\n",
             tools.module->instance, tools.config.file, in.L1_mm, s[0].name, s[1].name, in.L2_mm, s[0].name, s[2].name);
  for (std::size_t i = 0; i < 3; ++i)
    fmt::print("  {}: {} sigma {:.4f} mm, range {} to {} mm, reading {:.3f} mm\n", s[i].name, s[i].plugin,
               tools.specs[i].noise_std_mm, tools.specs[i].range_near_mm, tools.specs[i].range_far_mm, in.s_mm[i]);
  return experiment::budget_command(in, std::cout, a.seed, a.samples);
}

int run_budget(const BudgetArgs& a) {
  return reporting_errors([&]() -> int {
    std::vector<core::Override> overrides;
    for (const auto& s : a.cfg.sets) overrides.push_back(core::parse_override(s));
    PerpTools tools(a.cfg.config, overrides, a.module, a.cfg.plugin_dirs);
    if (a.radius_mm && !(*a.radius_mm > 0.0)) {
      fmt::print(std::cerr, "mint: error: --radius: expected a radius > 0 mm, got {}\n", *a.radius_mm);
      return kExitConfigError;
    }
    int rc = 0;
    if (tools.layout.sensors.size() == 3) {
      rc = eq2_eq3_budget(tools, a);
    } else {
      fmt::print(
          "{} has {} sensors: Eq. 2 and 3 are for three; the instrument error below is the Monte Carlo "
          "through the configured estimator\n",
          tools.module->instance, tools.layout.sensors.size());
    }
    CurvatureBudgetOptions o;
    o.radius_mm = a.radius_mm;
    o.seed = a.seed;
    o.samples = std::min<std::uint64_t>(a.samples, 20000);
    o.out_dir = a.out;
    const bool ok = curvature_budget(tools, o, std::cout);
    return rc == 0 && ok ? kExitOk : kExitFailure;
  });
}

}  // namespace

void add_budget_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<BudgetArgs>();
  auto* cmd = app.add_subcommand("budget",
                                 "error budget of the sensor layout (Eq. 2, Eq. 3, Monte Carlo, principle error on "
                                 "curved skins, best spot radius)");
  add_config_options(*cmd, a->cfg);
  cmd->add_option("--module", a->module, "module instance (default: the first perpendicularity module)");
  cmd->add_option("--samples", a->samples, "Monte-Carlo samples (default 100000)");
  cmd->add_option("--seed", a->seed, "Monte-Carlo seed");
  cmd->add_option(
      "--radius", a->radius_mm,
      "the part's radius in mm: the principle (curvature) error on a cylinder along x, along y and a sphere");
  cmd->add_option("--out", a->out, "where the spot-radius table and plot go (default runs/budget)");
  cmd->callback([&action, a] { action = [a] { return run_budget(*a); }; });
}

}  // namespace mint::perp_tools
