// mint calibrate: sensor offsets and gains from gauge-block readings, the sensors' beam poses
// from readings on a flat plate, and simulated data for both (docs/calibration.md).
#include "perp_commands.hpp"
#include "perp_tools.hpp"

#include <mint/calibration/offsets.hpp>
#include <mint/calibration/pose_fit.hpp>
#include <mint/calibration/pose_set_check.hpp>
#include <mint/calibration/simulate.hpp>
#include <mint/calibration/snippets.hpp>
#include <mint/sdk/geometry.hpp>

#include <fmt/core.h>
#include <fmt/ostream.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <iostream>

namespace mint::perp_tools {

namespace {

namespace cal = mint::calibration;

std::vector<double> parse_numbers(const std::string& option, const std::string& text) {
  std::vector<double> out;
  std::size_t i = 0;
  while (i <= text.size()) {
    const auto comma = text.find(',', i);
    const std::string item = text.substr(i, comma == std::string::npos ? std::string::npos : comma - i);
    double v = 0;
    const auto [p, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || p != item.data() + item.size() || !std::isfinite(v))
      throw std::runtime_error(option + ": '" + item + "' is not a number");
    out.push_back(v);
    if (comma == std::string::npos) break;
    i = comma + 1;
  }
  return out;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
  out << text;
  if (!out) throw std::runtime_error("cannot write '" + path + "'");
}

// Runs a subcommand body, mapping exceptions onto the shared exit codes.
template <class F>
int guarded(F&& body) {
  return reporting_errors([&]() -> int { return body(); });
}

// The configuration's perpendicularity module as calibration input.
struct ModuleGeometry {
  std::vector<std::string> names;
  std::vector<sdk::Beam> flange_beams;     // F_H_Si: origin, z
  std::vector<sdk::Pose> module_T_sensor;  // S_H_Si
  sdk::Pose flange_T_module = sdk::Pose::Identity();
  std::vector<sdk::SensorSpec> specs;
};

ModuleGeometry geometry_of(const std::string& config, const std::vector<std::string>& sets, const std::string& module,
                           const std::vector<std::string>& plugin_dirs) {
  std::vector<core::Override> overrides;
  for (const auto& s : sets) overrides.push_back(core::parse_override(s));
  PerpTools tools(config, overrides, module, plugin_dirs);
  ModuleGeometry g;
  g.flange_T_module = tools.layout.flange_T_module;
  for (const auto& s : tools.layout.sensors) {
    g.names.push_back(s.name);
    g.module_T_sensor.push_back(s.module_T_sensor);
    const sdk::Pose f = g.flange_T_module * s.module_T_sensor;
    g.flange_beams.push_back({f.translation(), f.linear().col(2)});
  }
  g.specs = tools.specs;
  return g;
}

// ---------------------------------------------------------------- offsets
struct OffsetsArgs {
  std::string file, out;
};

int run_offsets(const OffsetsArgs& a) {
  return guarded([&] {
    const auto fits = cal::fit_offsets(cal::read_gauge_csv(a.file));
    fmt::print("{:<8} {:>8} {:>5} {:>12} {:>12} {:>12} {:>12} {:>12} {:>14}\n", "sensor", "readings", "refs",
               "reads@0_mm", "slope", "offset_mm", "gain", "resid_rms_mm", "repeat_1s_mm");
    bool warned = false;
    for (const auto& f : fits) {
      fmt::print("{:<8} {:>8} {:>5} {:>12.5f} {:>12.7f} {:>12.5f} {:>12.7f} {:>12.5f} {:>14.5f}\n", f.sensor,
                 f.readings, f.references, f.reading_at_zero_mm, f.slope, f.offset_mm, f.gain, f.residual_rms_mm,
                 f.repeatability_mm);
      if (f.nonlinear_warning) {
        warned = true;
        fmt::print(std::cerr,
                   "mint: warning: {}: the residual ({:.4f} mm RMS) is more than twice the repeatability "
                   "({:.4f} mm): the sensor is not linear over these references, or a gauge stack was "
                   "misread; check the largest residual ({:.4f} mm)\n",
                   f.sensor, f.residual_rms_mm, f.repeatability_mm, f.max_abs_residual_mm);
      }
    }
    const std::string yaml = cal::offsets_yaml(fits, a.file);
    if (a.out.empty()) {
      fmt::print("\n{}", yaml);
    } else {
      write_text(a.out, yaml);
      fmt::print("wrote {}\n", a.out);
    }
    return warned ? kExitFailure : kExitOk;
  });
}

// ---------------------------------------------------------------- poses
struct PosesArgs {
  std::string file, config, module, out, zeros = "first";
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;  // --plugin-path
  double noise_mm = -1;
  double max_std_deg = 0.05, max_std_mm = 0.05;
  bool skip_checks = false;
};

int run_poses(const PosesArgs& a) {
  return guarded([&] {
    const ModuleGeometry g = geometry_of(a.config, a.sets, a.module, a.plugin_dirs);
    const auto readings = cal::read_plate_csv(a.file, g.names);

    const auto report = cal::check_pose_set(g.names, readings, g.flange_T_module.linear(), cal::PoseSetLimits{});
    fmt::print(
        "pose set: {} readings, {} orientations, tilt spread {:.2f} / {:.2f} deg (1 sigma), stand-off "
        "spread",
        readings.size(), report.orientations, report.tilt_spread_major_deg, report.tilt_spread_minor_deg);
    for (std::size_t i = 0; i < g.names.size(); ++i)
      fmt::print(" {} {:.2f} mm", g.names[i], report.standoff_spread_mm[i]);
    fmt::print("\n");
    if (!report.ok()) {
      for (const auto& p : report.problems) fmt::print(std::cerr, "mint: pose set: {}\n", p);
      if (!a.skip_checks) {
        fmt::print(std::cerr,
                   "mint: error: the pose set cannot calibrate the beams (see above; "
                   "--skip-checks fits anyway)\n");
        return kExitFailure;
      }
    }

    cal::PoseFitOptions o;
    if (a.zeros == "first") o.zeros = cal::ZeroGauge::first_sensor;
    else if (a.zeros == "nominal") o.zeros = cal::ZeroGauge::all_nominal;
    else throw std::runtime_error("--zeros: expected 'first' or 'nominal', got '" + a.zeros + "'");
    o.flange_R_module = g.flange_T_module.linear();
    if (a.noise_mm >= 0) {
      o.noise_std_mm = a.noise_mm;
    } else {
      for (const auto& s : g.specs) o.noise_std_mm = std::max(o.noise_std_mm, s.noise_std_mm);
    }

    cal::PoseFit fit;
    try {
      fit = cal::fit_sensor_poses(g.names, g.flange_beams, readings, o);
    } catch (const cal::PoseSetError& e) {
      fmt::print(std::cerr, "mint: error: {}\n", e.what());
      fmt::print(std::cerr,
                 "mint: advice: present the plate at 5 x 5 tilts of up to +-15 deg about the module's "
                 "x and y axes, at three stand-offs (near, middle, far), and slide the module "
                 "across the plate by +-50 mm (docs/calibration.md)\n");
      return kExitFailure;
    }

    fmt::print(
        "fit: {} readings, {} unknowns, {} iterations, residual {:.5f} mm RMS (sigma used {:.5f} mm), "
        "relative singular value {:.1e}\n",
        fit.readings, fit.parameters, fit.iterations, fit.residual_rms_mm, fit.sigma_mm, fit.relative_singular_min);
    fmt::print("plate (BASE): normal [{:.7f}, {:.7f}, {:.7f}], n.p = {:.4f} mm\n", fit.plate.normal.x(),
               fit.plate.normal.y(), fit.plate.normal.z(), fit.plate.offset_mm);
    fmt::print(
        "{:<6} {:>8} {:>10} {:>10} {:>6} | change from nominal: {:>9} {:>9} {:>9} | 1 sigma: {:>9} {:>9} {:>9}\n",
        "sensor", "readings", "rms_mm", "max_mm", "line", "dir_deg", "lat_mm", "zero_mm", "dir_deg", "lat_mm",
        "zero_mm");
    bool too_uncertain = false;
    for (std::size_t i = 0; i < g.names.size(); ++i) {
      const auto& s = fit.sensors[i];
      fmt::print(
          "{:<6} {:>8} {:>10.5f} {:>10.5f} {:>6} |                      {:>9.4f} {:>9.4f} {:>9.4f} |          "
          "{:>9.5f} {:>9.5f} {:>9}\n",
          g.names[i], s.readings, s.residual_rms_mm, s.max_abs_residual_mm, s.worst_line, s.direction_change_deg,
          s.lateral_change_mm, s.zero_change_mm, s.direction_std_deg, s.lateral_std_mm,
          s.zero_fixed ? std::string("fixed") : fmt::format("{:.5f}", s.zero_std_mm));
      if (s.direction_std_deg > a.max_std_deg || s.lateral_std_mm > a.max_std_mm || s.zero_std_mm > a.max_std_mm)
        too_uncertain = true;
      if (s.max_abs_residual_mm > 5.0 * fit.sigma_mm)
        fmt::print(std::cerr,
                   "mint: warning: {}: a residual of {:.4f} mm (line {}) is more than 5 sigma: a "
                   "misread or a pose recorded at the wrong time?\n",
                   g.names[i], s.max_abs_residual_mm, s.worst_line);
    }
    fmt::print(
        "implied accuracy of the plane estimate (1 sigma, square plate at the mean stand-off): "
        "{:.5f} deg about x, {:.5f} deg about y\n",
        fit.tilt_rx_std_deg, fit.tilt_ry_std_deg);
    if (too_uncertain) {
      fmt::print(std::cerr,
                 "mint: error: the predicted uncertainty exceeds --max-std-deg {} / --max-std-mm {}: "
                 "add poses (larger tilts, a wider stand-off spread, more readings per pose); no "
                 "snippet written\n",
                 a.max_std_deg, a.max_std_mm);
      return kExitFailure;
    }
    const std::string yaml = cal::poses_yaml(g.names, g.flange_T_module, g.module_T_sensor, fit, a.file);
    if (a.out.empty()) {
      fmt::print("\n{}", yaml);
    } else {
      write_text(a.out, yaml);
      fmt::print("wrote {}\n", a.out);
    }
    return kExitOk;
  });
}

// ---------------------------------------------------------------- simulate-poses
struct SimPosesArgs {
  std::string config, module, out, truth;
  std::vector<std::string> sets;
  std::vector<std::string> plugin_dirs;  // --plugin-path
  std::string home = "1200,0,0,0,0,0";
  std::string standoff_offsets = "-20,0,20";
  double standoff_mm = -1;
  double lateral_mm = 0.3, zero_mm = 0.05, angle_deg = 0.5;
  double tilt_deg = 15, slide_mm = 50;
  int tilt_steps = 5, slide_steps = 3, repeats = 20;
  double noise_mm = -1, robot_noise_mm = 0, robot_noise_deg = 0;
  std::uint64_t seed = 1;
};

int run_sim_poses(const SimPosesArgs& a) {
  return guarded([&] {
    const ModuleGeometry g = geometry_of(a.config, a.sets, a.module, a.plugin_dirs);
    const auto home = parse_numbers("--home", a.home);
    if (home.size() != 6) throw std::runtime_error("--home: expected X,Y,Z,A,B,C (6 numbers)");
    cal::PlateSimulation sim;
    sim.home_base_T_flange = sdk::pose_from_kuka({home[0], home[1], home[2], home[3], home[4], home[5]});
    sim.flange_T_module = g.flange_T_module;
    // The truth: the nominal beams moved by the given amounts; the first sensor's zero stays
    // nominal (the gauge the fit uses by default).
    sim.true_flange_beams = cal::perturb_beams(g.flange_beams, a.lateral_mm, a.zero_mm, a.angle_deg, a.seed);
    {
      const sdk::Vec3 d = g.flange_beams[0].direction;
      auto& o = sim.true_flange_beams[0].origin_mm;
      o -= d.dot(o - g.flange_beams[0].origin_mm) * d;
    }
    double near = 0, far = 1e9, noise = 0;
    for (const auto& s : g.specs) {
      sim.range_near_mm.push_back(s.range_near_mm);
      sim.range_far_mm.push_back(s.range_far_mm);
      near = std::max(near, s.range_near_mm);
      far = std::min(far, s.range_far_mm);
      noise = std::max(noise, s.noise_std_mm);
    }
    sim.standoff_mm = a.standoff_mm > 0 ? a.standoff_mm : 0.5 * (near + far);
    sim.standoff_offsets_mm = parse_numbers("--standoff-offsets", a.standoff_offsets);
    sim.max_tilt_deg = a.tilt_deg;
    sim.tilt_steps = a.tilt_steps;
    sim.slide_mm = a.slide_mm;
    sim.slide_steps = a.slide_steps;
    sim.repeats = a.repeats;
    sim.noise_std_mm = a.noise_mm >= 0 ? a.noise_mm : noise;
    sim.robot_noise_mm = a.robot_noise_mm;
    sim.robot_noise_deg = a.robot_noise_deg;
    sim.plate_tilt_deg = {0.7, -0.4};
    sim.seed = a.seed;
    const auto data = cal::simulate_plate_readings(sim);
    write_text(a.out, cal::plate_csv(data.readings, g.names));
    fmt::print("wrote {}: {} poses, {} readings (noise {:.4f} mm 1 sigma, stand-off {:.1f} mm)\n", a.out, data.poses,
               data.readings.size(), sim.noise_std_mm, sim.standoff_mm);
    if (!a.truth.empty()) {
      cal::PoseFit truth;
      truth.readings = data.readings.size();
      for (const auto& b : sim.true_flange_beams) {
        cal::SensorPoseFit s;
        s.fitted = b;
        truth.sensors.push_back(s);
      }
      write_text(a.truth, "# the truth of the simulation (fit figures in the header do not apply)\n" +
                              cal::poses_yaml(g.names, g.flange_T_module, g.module_T_sensor, truth, a.out));
      fmt::print("wrote {}: the true sensor poses\n", a.truth);
    }
    return kExitOk;
  });
}

// ---------------------------------------------------------------- simulate-offsets
struct SimOffsetsArgs {
  std::string out, sensors = "S1,S2,S3", references = "60,70,80,90,100";
  double offset_mm = 0.2, gain_error = 0.002, noise_mm = 0.005;
  int repeats = 10;
  std::uint64_t seed = 1;
};

int run_sim_offsets(const SimOffsetsArgs& a) {
  return guarded([&] {
    cal::GaugeSimulation sim;
    std::size_t i = 0;
    while (i <= a.sensors.size()) {
      const auto comma = a.sensors.find(',', i);
      sim.sensors.push_back(a.sensors.substr(i, comma == std::string::npos ? std::string::npos : comma - i));
      if (comma == std::string::npos) break;
      i = comma + 1;
    }
    // Sensor k reads (k+1)·offset too much at zero and has a gain error of ±(k+1)·gain_error.
    for (std::size_t k = 0; k < sim.sensors.size(); ++k) {
      const double sign = k % 2 == 0 ? 1.0 : -1.0;
      sim.reading_at_zero_mm.push_back(static_cast<double>(k + 1) * a.offset_mm * sign);
      sim.slope.push_back(1.0 + sign * static_cast<double>(k + 1) * a.gain_error);
      sim.noise_std_mm.push_back(a.noise_mm);
    }
    sim.references_mm = parse_numbers("--references", a.references);
    sim.repeats = a.repeats;
    sim.seed = a.seed;
    write_text(a.out, cal::gauge_csv(cal::simulate_gauge_readings(sim)));
    fmt::print("wrote {}: sensor k reads a + b*x with", a.out);
    for (std::size_t k = 0; k < sim.sensors.size(); ++k)
      fmt::print(" {}: a = {:.4f} mm, b = {:.5f};", sim.sensors[k], sim.reading_at_zero_mm[k], sim.slope[k]);
    fmt::print("\n");
    return kExitOk;
  });
}

}  // namespace

void add_calibrate_command(CLI::App& app, Action& action) {
  auto* cal_cmd =
      app.add_subcommand("calibrate", "calibrate sensors: offsets and gains (gauge blocks), beam poses (flat plate)");
  cal_cmd->require_subcommand(1);

  {
    auto a = std::make_shared<OffsetsArgs>();
    auto* cmd =
        cal_cmd->add_subcommand("offsets", "offset and gain per sensor from a CSV of sensor,reference_mm,reading_mm");
    cmd->add_option("file", a->file, "gauge-block readings (CSV)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--out", a->out, "write the YAML snippet here (default: print it)");
    cmd->callback([&action, a] { action = [a] { return run_offsets(*a); }; });
  }
  {
    auto a = std::make_shared<PosesArgs>();
    auto* cmd =
        cal_cmd->add_subcommand("poses", "sensor beam poses from readings on a flat plate at known flange poses");
    cmd->add_option("file", a->file, "plate readings (CSV: x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,sensor,reading_mm)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--config", a->config, "configuration with the nominal layout (the fit's start)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--set", a->sets, "override a configuration value: key.path=value (repeatable)");
    cmd->add_option("--plugin-path", a->plugin_dirs, "extra plugin directory (repeatable)")->type_name("DIR");
    cmd->add_option("--module", a->module, "module instance (default: the first perpendicularity module)");
    cmd->add_option("--out", a->out, "write the YAML snippet here (default: print it)");
    cmd->add_option("--zeros", a->zeros,
                    "gauge of the beams' zeros: first (S1 nominal, others fitted) | nominal (all nominal)");
    cmd->add_option("--noise-mm", a->noise_mm,
                    "reading noise (1 sigma) for the uncertainties (default: the sensors' spec)");
    cmd->add_option("--max-std-deg", a->max_std_deg, "refuse when a beam direction's 1 sigma exceeds this");
    cmd->add_option("--max-std-mm", a->max_std_mm, "refuse when a beam origin's 1 sigma exceeds this");
    cmd->add_flag("--skip-checks", a->skip_checks, "fit even when the pose-set checks fail");
    cmd->callback([&action, a] { action = [a] { return run_poses(*a); }; });
  }
  {
    auto a = std::make_shared<SimPosesArgs>();
    auto* cmd =
        cal_cmd->add_subcommand("simulate-poses", "write simulated plate readings for a configuration's module");
    cmd->add_option("--config", a->config, "configuration with the nominal layout")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--set", a->sets, "override a configuration value: key.path=value (repeatable)");
    cmd->add_option("--plugin-path", a->plugin_dirs, "extra plugin directory (repeatable)")->type_name("DIR");
    cmd->add_option("--module", a->module, "module instance (default: the first perpendicularity module)");
    cmd->add_option("--out", a->out, "CSV to write")->required();
    cmd->add_option("--truth", a->truth, "also write the true sensor poses (YAML)");
    cmd->add_option("--home", a->home, "flange pose X,Y,Z,A,B,C where the module is square to the plate");
    cmd->add_option("--standoff-mm", a->standoff_mm, "middle stand-off (default: mid-range of the sensors)");
    cmd->add_option("--standoff-offsets", a->standoff_offsets, "stand-offs relative to the middle, mm: -20,0,20");
    cmd->add_option("--tilt-deg", a->tilt_deg, "largest tilt about the module's x and y");
    cmd->add_option("--tilt-steps", a->tilt_steps, "tilt values per axis (grid)");
    cmd->add_option("--slide-mm", a->slide_mm, "largest slide across the plate");
    cmd->add_option("--slide-steps", a->slide_steps, "slide values per axis (grid; 0 = none)");
    cmd->add_option("--repeats", a->repeats, "readings per sensor at each pose");
    cmd->add_option("--noise-mm", a->noise_mm, "reading noise, 1 sigma (default: the sensors' spec)");
    cmd->add_option("--robot-noise-mm", a->robot_noise_mm, "error of the reported FIST position, 1 sigma per axis");
    cmd->add_option("--robot-noise-deg", a->robot_noise_deg,
                    "error of the reported FIST orientation, 1 sigma per axis");
    cmd->add_option("--perturb-mm", a->lateral_mm, "true beam origins off nominal across the beam");
    cmd->add_option("--perturb-zero-mm", a->zero_mm, "true zeros off nominal along the beam (not S1)");
    cmd->add_option("--perturb-deg", a->angle_deg, "true beam directions off nominal");
    cmd->add_option("--seed", a->seed, "random seed");
    cmd->callback([&action, a] { action = [a] { return run_sim_poses(*a); }; });
  }
  {
    auto a = std::make_shared<SimOffsetsArgs>();
    auto* cmd = cal_cmd->add_subcommand("simulate-offsets", "write simulated gauge-block readings");
    cmd->add_option("--out", a->out, "CSV to write")->required();
    cmd->add_option("--sensors", a->sensors, "sensor names: S1,S2,S3");
    cmd->add_option("--references", a->references, "gauge stack distances, mm: 60,70,80,90,100");
    cmd->add_option("--offset-mm", a->offset_mm, "sensor k reads ±(k+1)·this at zero");
    cmd->add_option("--gain-error", a->gain_error, "sensor k's slope is 1 ± (k+1)·this");
    cmd->add_option("--noise-mm", a->noise_mm, "reading noise, 1 sigma");
    cmd->add_option("--repeats", a->repeats, "readings per sensor at each reference");
    cmd->add_option("--seed", a->seed, "random seed");
    cmd->callback([&action, a] { action = [a] { return run_sim_offsets(*a); }; });
  }
}

}  // namespace mint::perp_tools
