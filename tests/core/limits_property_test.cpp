// Property, through the whole runtime: whatever a module asks (the chaos module: random, huge,
// zero, repeated and non-finite increments in all six DOF), the stream the core commands, as
// recorded in run.csv, stays within every configured limit: the step, the step change (rate)
// and the total since activation.
#include <mint/core/runtime.hpp>
#include <mint/sdk/geometry.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_csv.hpp"

using namespace mint;

namespace {

constexpr double kStepDeg = 0.2, kStepMm = 2.0;
constexpr double kChangeDeg = 0.05, kChangeMm = 0.5;
constexpr double kTotalDeg = 3.0, kTotalMm = 30.0;
constexpr std::uint64_t kCycles = 20'000;

std::string config() {
  std::ostringstream y;
  y << "mint: 1\n"
       "cycle: { period_ms: 12, clock: offline, seed: 5 }\n"
       "limits:\n"
    << "  max_step_rotation_deg: " << kStepDeg << "\n  max_step_translation_mm: " << kStepMm
    << "\n  max_step_change_rotation_deg: " << kChangeDeg << "\n  max_step_change_translation_mm: " << kChangeMm
    << "\n  max_total_rotation_deg: " << kTotalDeg << "\n  max_total_translation_mm: " << kTotalMm
    << "\nrobot:\n"
       "  plugin: sim_kuka\n"
       "  params:\n"
       "    max_step_rotation_deg: 10\n"  // the robot's own limits out of the way: the core's are tested
       "    max_step_translation_mm: 100\n"
       "    start_flange: { xyz_mm: [1200, 0, 0], abc_deg: [0, 0, 0] }\n"
       "modules:\n"
       "  - { name: chaos, plugin: chaos, on_fault: hold }\n";
  return y.str();
}

using Table = test_support::RunCsv;
Table read_csv(const std::filesystem::path& file) { return test_support::read_run_csv(file); }

}  // namespace

TEST(LimitsProperty, WhateverAModuleAsksTheCommandedStreamStaysWithinEveryLimit) {
  const std::filesystem::path dir = std::filesystem::path(MINT_BINARY_DIR) / "test-output" / "limits_property";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "chaos.yaml") << config();
  core::PluginLoader loader({MINT_BUILD_PLUGIN_DIR, MINT_FAULT_PLUGIN_DIR});
  core::Runtime rt(core::load_config((dir / "chaos.yaml").string()), loader);
  core::RunOptions opt;
  opt.out_dir = dir / "run";
  opt.quiet = true;
  opt.stop_after.cycles = kCycles;
  const core::RunResult r = rt.run(opt);
  ASSERT_EQ(r.cycles, kCycles);
  const Table t = read_csv(r.csv);
  ASSERT_EQ(t.rows.size(), kCycles);

  const std::size_t cx = t.col("core.cmd_x_mm"), crx = t.col("core.cmd_rx_deg"), fault = t.col("core.fault");
  sdk::Vec3 prev_w = sdk::Vec3::Zero(), prev_t = sdk::Vec3::Zero();
  sdk::Pose total = sdk::Pose::Identity();
  std::uint64_t holds = 0, refused = 0, moving = 0, at_change_limit = 0, at_step_limit = 0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) {
    const auto& row = t.rows[i];
    const sdk::Vec3 tr(row[cx], row[cx + 1], row[cx + 2]);
    const sdk::Vec3 w = sdk::Vec3(row[crx], row[crx + 1], row[crx + 2]) * (M_PI / 180.0);
    ASSERT_TRUE(tr.allFinite() && w.allFinite()) << "tick " << i;
    if (row[fault] != 0) ++refused;
    ASSERT_LE(w.norm(), sdk::deg2rad(kStepDeg) + 1e-12) << "tick " << i;
    ASSERT_LE(tr.norm(), kStepMm + 1e-9) << "tick " << i;
    const bool hold = w.norm() == 0 && tr.norm() == 0;
    if (hold) {
      ++holds;
    } else {
      ++moving;
      ASSERT_LE((w - prev_w).norm(), sdk::deg2rad(kChangeDeg) + 1e-12) << "tick " << i;
      ASSERT_LE((tr - prev_t).norm(), kChangeMm + 1e-9) << "tick " << i;
      if ((w - prev_w).norm() > sdk::deg2rad(kChangeDeg) * 0.999 || (tr - prev_t).norm() > kChangeMm * 0.999)
        ++at_change_limit;
      if (w.norm() > sdk::deg2rad(kStepDeg) * 0.999 || tr.norm() > kStepMm * 0.999) ++at_step_limit;
    }
    sdk::Pose inc = sdk::Pose::Identity();
    if (w.norm() > 0) inc.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    inc.translation() = tr;
    total = total * inc;
    ASSERT_LE(sdk::rotation_angle_rad(total.linear()), sdk::deg2rad(kTotalDeg) + 1e-9) << "tick " << i;
    ASSERT_LE(total.translation().norm(), kTotalMm + 1e-6) << "tick " << i;
    prev_w = w;
    prev_t = tr;
  }
  // The property is not vacuous: the stream moved, and every limit was reached.
  std::printf(
      "[ chaos ] %llu ticks: %llu moving (%llu at the change limit, %llu at the step limit), "
      "%llu holds, %llu refused as garbage; total at the end %.3f deg / %.3f mm\n",
      static_cast<unsigned long long>(kCycles), static_cast<unsigned long long>(moving),
      static_cast<unsigned long long>(at_change_limit), static_cast<unsigned long long>(at_step_limit),
      static_cast<unsigned long long>(holds), static_cast<unsigned long long>(refused),
      sdk::rad2deg(sdk::rotation_angle_rad(total.linear())), total.translation().norm());
  EXPECT_GT(moving, kCycles / 4);  // the rest: asked holds, garbage, and refusals at the totals
  EXPECT_GT(at_change_limit, 100u);
  EXPECT_GT(at_step_limit, 100u);
  EXPECT_GT(refused, 50u) << "the non-finite requests were refused (core.fault)";
  EXPECT_GT(r.limited_steps, 1000u);
  const bool total_reached = sdk::rotation_angle_rad(total.linear()) > sdk::deg2rad(kTotalDeg) * 0.9 ||
                             total.translation().norm() > kTotalMm * 0.9;
  EXPECT_TRUE(total_reached) << "a random walk of 20 000 steps reaches a total limit";
}
