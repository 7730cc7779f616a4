// `mint budget`: the error budget of a perpendicularity module's sensor layout (Eq. 2, Eq. 3 and
// a Monte Carlo), from the configured sensors' declared figures.
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/experiment/commands.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <iostream>

namespace mint::perp_tools {

namespace {

struct BudgetArgs {
  ConfigOptions cfg;
  std::string module;
  std::uint64_t samples = experiment::kBudgetSamples;
  std::uint64_t seed = experiment::kBudgetSeed;
};

int run_budget(const BudgetArgs& a) {
  return reporting_errors([&]() -> int {
    std::vector<core::Override> overrides;
    for (const auto& s : a.cfg.sets) overrides.push_back(core::parse_override(s));
    PerpTools tools(a.cfg.config, overrides, a.module, a.cfg.plugin_dirs);
    const auto& s = tools.layout.sensors;
    if (s.size() != 3) {
      fmt::print(std::cerr, "mint: error: the budget of Eq. 2 and 3 is for three sensors; {} has {}\n",
                 tools.module->instance, s.size());
      return kExitFailure;
    }
    experiment::BudgetInput in{};
    in.L1_mm = (s[1].module_T_sensor.translation() - s[0].module_T_sensor.translation()).norm();
    in.L2_mm = (s[2].module_T_sensor.translation() - s[0].module_T_sensor.translation()).norm();
    in.dL1_mm = 0.0;
    in.dL2_mm = 0.0;
    for (int i = 0; i < 3; ++i) {
      in.sigma_mm[i] = tools.specs[static_cast<std::size_t>(i)].noise_std_mm;
      const auto& sp = tools.specs[static_cast<std::size_t>(i)];
      in.s_mm[i] = 0.5 * (sp.range_near_mm + sp.range_far_mm);  // square, mid-range
    }
    in.s_mm[1] = in.s_mm[2] = in.s_mm[0];
    in.accuracy_basis = "repeatability (1 sigma) declared by the configured sensor models";
    fmt::print("layout of {} in {}: L1 = {:.3f} mm ({} - {}), L2 = {:.3f} mm ({} - {})\n", tools.module->instance,
               tools.config.file, in.L1_mm, s[0].name, s[1].name, in.L2_mm, s[0].name, s[2].name);
    for (std::size_t i = 0; i < 3; ++i)
      fmt::print("  {}: {} sigma {:.4f} mm, range {} to {} mm\n", s[i].name, s[i].plugin, tools.specs[i].noise_std_mm,
                 tools.specs[i].range_near_mm, tools.specs[i].range_far_mm);
    return experiment::budget_command(in, std::cout, a.seed, a.samples) == 0 ? kExitOk : kExitFailure;
  });
}

}  // namespace

void add_budget_command(CLI::App& app, Action& action) {
  auto a = std::make_shared<BudgetArgs>();
  auto* cmd = app.add_subcommand("budget", "error budget of the sensor layout (Eq. 2, Eq. 3, Monte Carlo)");
  add_config_options(*cmd, a->cfg);
  cmd->add_option("--module", a->module, "module instance (default: the first perpendicularity module)");
  cmd->add_option("--samples", a->samples, "Monte-Carlo samples (default 100000)");
  cmd->add_option("--seed", a->seed, "Monte-Carlo seed");
  cmd->callback([&action, a] { action = [a] { return run_budget(*a); }; });
}

}  // namespace mint::perp_tools
