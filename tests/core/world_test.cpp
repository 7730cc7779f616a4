// The runtime and the world (plugins of the kind `world`, here sim_plane): created first (its
// service exists for the sensors), advanced every tick right after receive() from the robot's
// reported state (closed form: a beam cast from a known FIST onto a known plane, the truth in a
// report frame), ending the run at the pattern's end, drawing from the robot's seed stream, and
// the `world:` block's located errors (also through a YAML alias).
#include "support/run_csv.hpp"

#include <mint/core/runtime.hpp>
#include <mint/sdk/geometry.hpp>
#include <mint/sdk/sim_world.hpp>
#include <plane_motion.hpp>
#include <plane_pattern.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace mint;
namespace fs = std::filesystem;

namespace {

core::PluginLoader& loader() {
  static core::PluginLoader l({MINT_BUILD_PLUGIN_DIR});
  return l;
}

fs::path fresh_dir(const std::string& name) {
  auto p = fs::path(MINT_BINARY_DIR) / "test-output" / "world" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// sim_kuka with its flange at the BASE origin turned by B = 3 deg, a no-op module, and the plane
// 700 mm along BASE z facing away (normal +z); the truth in a frame 550 mm along the flange's z.
std::string config(const std::string& world_extra = "", const std::string& seed = "1") {
  return "mint: 1\n"
         "cycle: { period_ms: 12, clock: offline, seed: " +
         seed +
         " }\n"
         "limits: { max_step_rotation_deg: 0.1, max_step_translation_mm: 1, max_total_rotation_deg: 10,\n"
         "          max_total_translation_mm: 20, max_step_change_rotation_deg: 0.2, max_step_change_translation_mm: 2 "
         "}\n"
         "robot:\n"
         "  plugin: sim_kuka\n"
         "  params: { max_step_rotation_deg: 0.5, max_step_translation_mm: 8,\n"
         "            start_flange: &flange { xyz_mm: [0, 0, 0], abc_deg: [0, 3, 0] } }\n"
         "modules:\n"
         "  - { name: perp, plugin: noop }\n"
         "world:\n"
         "  plugin: sim_plane\n"
         "  params:\n"
         "    plane: { xyz_mm: [0, 0, 700], abc_deg: [0, 0, 0] }\n"
         "    actuation_noise_deg: 0\n"
         "    report_frames: { perp: { xyz_mm: [0, 0, 550] } }\n" +
         world_extra;
}

core::RunResult run(core::Runtime& rt, const fs::path& dir, std::uint64_t cycles) {
  core::RunOptions opt;
  opt.out_dir = dir;
  opt.quiet = true;
  opt.stop_after.cycles = cycles;
  return rt.run(opt);
}

std::string creation_error(const std::string& yaml) {
  try {
    core::Runtime rt(core::parse_config(yaml, "world.yaml"), loader());
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RuntimeWorld, AdvancesTheWorldFromTheRobotsReportedPose) {
  const fs::path dir = fresh_dir("closed_form");
  core::Runtime rt(core::parse_config(config(), "world.yaml"), loader());
  ASSERT_NE(rt.world(), nullptr);
  const auto* sim = dynamic_cast<const sdk::SimWorld*>(rt.world());
  ASSERT_NE(sim, nullptr) << "sim_plane is the sim_world service";
  const core::RunResult r = run(rt, dir, 10);
  EXPECT_EQ(r.stop_reason, "completed");
  EXPECT_EQ(r.world_errors, 0u);

  // The beam along the flange's z, (sin 3 deg, 0, cos 3 deg) in BASE, from the flange origin
  // meets the plane z = 700 after 700 / cos(3 deg); from the frame's origin 550 mm less.
  const double b = sdk::deg2rad(3.0);
  EXPECT_NEAR(sim->cast_beam_mm(sdk::Beam{}), 700.0 / std::cos(b), 1e-9);
  EXPECT_NEAR(sim->cast_beam_mm(sdk::Beam{sdk::Vec3(0, 0, 550), sdk::Vec3::UnitZ()}), 700.0 / std::cos(b) - 550.0,
              1e-9);
  EXPECT_TRUE(sim->true_flange_in_base().isApprox(sdk::pose_from_kuka({0, 0, 0, 0, 3, 0}), 1e-12));
  EXPECT_EQ(sim->sim_time_ns(), 9 * 12'000'000) << "the last tick's stamp (tick 9)";

  // Every row: the world was advanced from that tick's state (time, FIST), and in the frame the
  // plane's normal is Ry(-3 deg) e_z: a tilt of -3 deg about y, none about x.
  const auto csv = test_support::read_run_csv(r.csv);
  ASSERT_EQ(csv.rows.size(), 10u);
  for (std::size_t k = 0; k < csv.rows.size(); ++k) {
    EXPECT_NEAR(csv.at(k, "world.time_s"), csv.at(k, "time_s"), 1e-12) << k;
    EXPECT_NEAR(csv.at(k, "world.flange_b_deg"), 3.0, 1e-9) << k;
    EXPECT_NEAR(csv.at(k, "world.perp.true_ry_deg"), -3.0, 1e-9) << k;
    EXPECT_NEAR(csv.at(k, "world.perp.true_rx_deg"), 0.0, 1e-9) << k;
    EXPECT_NEAR(csv.at(k, "world.perp.b_deg"), 3.0, 1e-9) << k;
  }
  // The world's columns come first: it was created first.
  EXPECT_EQ(csv.header.at(1), "world.plane_a_deg");

  nlohmann::json summary;
  std::ifstream(r.summary) >> summary;
  EXPECT_EQ(summary["plugins"]["world"]["advances"].get<double>(), 10.0);
  EXPECT_EQ(summary["plugins"]["world"]["time"], "stamp");
  EXPECT_EQ(summary["world_errors"].get<double>(), 0.0);
}

TEST(RuntimeWorld, TheWorldEndsTheRunAtThePatternsEnd) {
  const fs::path dir = fresh_dir("pattern_end");
  std::ofstream(dir / "short.yaml") << "pattern: 1\nhold_s: 0.03\nsegments:\n  - { abc_deg: [0, 0, 0] }\n"
                                       "  - { abc_deg: [0, 1, 0] }\n";
  core::Runtime rt(core::parse_config(config("    pattern: " + (dir / "short.yaml").string() + "\n"), "world.yaml"),
                   loader());
  const core::RunResult r = run(rt, dir / "run", 1000);
  // 60 ms of pattern at 12 ms: ticks 0..4 run, tick 5 (t = 60 ms) is the end.
  EXPECT_EQ(r.stop_reason, "world ended (world)");
  EXPECT_EQ(r.cycles, 5u);
  EXPECT_EQ(r.rows_written, 5u);
  nlohmann::json summary;
  std::ifstream(r.summary) >> summary;
  EXPECT_EQ(summary["plugins"]["world"]["pattern_ended"], "yes");
  EXPECT_NEAR(summary["plugins"]["world"]["pattern_duration_s"].get<double>(), 0.06, 1e-12);

  // Without stop_at_pattern_end the run goes on, the last segment held.
  core::Runtime on(
      core::parse_config(config("    pattern: " + (dir / "short.yaml").string() + "\n    stop_at_pattern_end: false\n"),
                         "world.yaml"),
      loader());
  const core::RunResult r2 = run(on, dir / "run2", 20);
  EXPECT_EQ(r2.stop_reason, "completed");
  EXPECT_EQ(r2.cycles, 20u);
}

TEST(RuntimeWorld, DrawsTheActuationNoiseFromTheRobotsSeedStream) {
  // The stream the plane's noise was drawn from while sim_kuka carried the world:
  // instance_seed(run seed, robot instance name). This is what keeps runs bit-identical per seed.
  const fs::path dir = fresh_dir("seed");
  const std::string pattern = std::string(MINT_SOURCE_DIR) + "/configs/patterns/paper_fig8.yaml";
  // The base config has actuation_noise_deg: 0; here the shipped 0.05.
  const std::string noisy = config("    pattern: " + pattern + "\n", "2017");
  const std::string with_noise = noisy.substr(0, noisy.find("    actuation_noise_deg: 0")) +
                                 "    actuation_noise_deg: 0.05\n" + noisy.substr(noisy.find("    report_frames"));
  core::Runtime noisy_rt(core::parse_config(with_noise, "world.yaml"), loader());
  const auto* sim = dynamic_cast<const sdk::SimWorld*>(noisy_rt.world());
  ASSERT_NE(sim, nullptr);
  const core::RunResult r = run(noisy_rt, dir, 1);
  ASSERT_EQ(r.cycles, 1u);
  const sdk::Pose origin = sdk::pose_from_kuka({0, 0, 700, 0, 0, 0});
  const sim::PlaneMotion robot_stream(origin, sim::PlanePattern::load(pattern), sdk::deg2rad(0.05),
                                      core::instance_seed(2017, "robot"));
  const sim::PlaneMotion world_stream(origin, sim::PlanePattern::load(pattern), sdk::deg2rad(0.05),
                                      core::instance_seed(2017, "world"));
  EXPECT_TRUE(sim->plane_in_base().isApprox(robot_stream.pose_at(0), 0.0)) << "bit-identical to the robot's stream";
  EXPECT_FALSE(sim->plane_in_base().isApprox(world_stream.pose_at(0), 1e-12)) << "the world's own name would differ";
}

TEST(RuntimeWorld, TheWorldBlocksErrorsAreLocated) {
  const std::string unknown = creation_error(config("    planes: 1\n"));
  EXPECT_NE(unknown.find("world.yaml:"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("world.params.planes: unknown key"), std::string::npos) << unknown;
  const std::string kind = creation_error(config().replace(config().find("plugin: sim_plane"), 17, "plugin: sim_kuka"));
  EXPECT_NE(kind.find("world plugin 'sim_kuka'"), std::string::npos) << kind;
  std::string named = config();
  named.replace(named.find("  plugin: sim_plane"), 19, "  name: robot\n  plugin: sim_plane");
  const std::string twice = creation_error(named);
  EXPECT_NE(twice.find("world.name: instance name 'robot' is the robot's or the core's"), std::string::npos) << twice;
  std::string scalar = config();
  scalar = scalar.substr(0, scalar.find("world:\n")) + "world: 3\n";
  const std::string not_map = creation_error(scalar);
  EXPECT_NE(not_map.find("world.yaml:11:"), std::string::npos) << not_map;
  EXPECT_NE(not_map.find("expected a map with at least `plugin:`"), std::string::npos) << not_map;
}

TEST(RuntimeWorld, AReportFrameAliasedToTheModulesMountKeepsItsLocation) {
  // The shipped configurations write the module frame once: `mount: &perp_frame {...}` and
  // `report_frames: { perp: *perp_frame }`. yaml-cpp resolves the alias to the anchored node: the
  // value is the mount's, an error names the world's key path at the anchor's line and column.
  std::string yaml = config();
  yaml.replace(yaml.find("    report_frames: { perp: { xyz_mm: [0, 0, 550] } }\n"), 53,
               "    report_frames: { perp: *flange }\n");
  const fs::path dir = fresh_dir("alias");
  core::Runtime rt(core::parse_config(yaml, "world.yaml"), loader());
  const auto r = run(rt, dir, 1);
  const auto csv = test_support::read_run_csv(r.csv);
  // The frame is the flange pose (0, 0, 0, 0, 3, 0) taken as F_H_frame: frame = FIST * FIST.
  EXPECT_NEAR(csv.at(0, "world.perp.b_deg"), 6.0, 1e-9);

  std::string bad = yaml;
  bad.replace(bad.find("&flange { xyz_mm: [0, 0, 0]"), 27, "&flange { xyz_mm: [0, 0]");
  const std::string e = creation_error(bad);
  EXPECT_NE(e.find("world.params.report_frames.perp.xyz_mm: expected a list of 3 numbers"), std::string::npos) << e;
  EXPECT_NE(e.find("world.yaml:8:"), std::string::npos) << "located at the anchor (line 8): " << e;
}
