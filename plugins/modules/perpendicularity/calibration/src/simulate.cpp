#include <mint/calibration/simulate.hpp>

#include <mint/sdk/geometry.hpp>

#include <fmt/core.h>

#include <cmath>
#include <numbers>
#include <random>

namespace mint::calibration {

using sdk::Mat3;
using sdk::Vec3;

namespace {

Vec3 random_unit_across(const Vec3& axis, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 2.0 * std::numbers::pi);
  const Vec3 seed = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 a = axis.cross(seed).normalized();
  const Vec3 b = axis.cross(a);
  const double phi = u(rng);
  return std::cos(phi) * a + std::sin(phi) * b;
}

Mat3 tilt(double about_x_rad, double about_y_rad) {
  return (Eigen::AngleAxisd(about_y_rad, Vec3::UnitY()) * Eigen::AngleAxisd(about_x_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

}  // namespace

std::vector<sdk::Beam> perturb_beams(const std::vector<sdk::Beam>& nominal, double lateral_mm, double zero_mm,
                                     double angle_deg, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<sdk::Beam> out;
  for (const auto& b : nominal) {
    const Vec3 d = b.direction.normalized();
    sdk::Beam p;
    p.origin_mm = b.origin_mm + lateral_mm * random_unit_across(d, rng) + zero_mm * d;
    const Vec3 turn_axis = random_unit_across(d, rng);
    p.direction = Eigen::AngleAxisd(sdk::deg2rad(angle_deg), turn_axis) * d;
    out.push_back(p);
  }
  return out;
}

SimulatedPlateData simulate_plate_readings(const PlateSimulation& sim) {
  const std::size_t ns = sim.true_flange_beams.size();
  std::mt19937_64 rng(sim.seed);
  std::normal_distribution<double> normal(0.0, 1.0);

  const sdk::Pose home_module = sim.home_base_T_flange * sim.flange_T_module;
  const sdk::Pose module_T_flange = sim.flange_T_module.inverse();
  // The pivot: the mean spot at the stand-off, in the module frame.
  Vec3 pivot_m = Vec3::Zero();
  for (const auto& b : sim.true_flange_beams) pivot_m += module_T_flange * b.origin_mm;
  pivot_m /= static_cast<double>(ns);
  pivot_m.z() += sim.standoff_mm;
  const Vec3 pivot = home_module * pivot_m;

  SimulatedPlateData out;
  out.plate.normal = home_module.linear() *
                     tilt(sdk::deg2rad(sim.plate_tilt_deg[0]), sdk::deg2rad(sim.plate_tilt_deg[1])) * Vec3::UnitZ();
  out.plate.offset_mm = out.plate.normal.dot(pivot);

  // One pose: the module turned by (about_x, about_y) about the pivot, moved back by dz along
  // the plate normal and across it by (sx, sy) along the module's home x and y.
  auto add_pose = [&](double about_x_deg, double about_y_deg, double dz, double sx, double sy) {
    sdk::Pose module = sdk::Pose::Identity();
    module.linear() = home_module.linear() * tilt(sdk::deg2rad(about_x_deg), sdk::deg2rad(about_y_deg));
    const Vec3 slide = home_module.linear() * Vec3(sx, sy, 0.0);
    module.translation() = pivot + slide - dz * out.plate.normal - module.linear() * pivot_m;
    const sdk::Pose flange = module * module_T_flange;
    // What the controller reports: the true pose with its error.
    sdk::Pose reported = flange;
    if (sim.robot_noise_mm > 0 || sim.robot_noise_deg > 0) {
      const Vec3 dt(normal(rng), normal(rng), normal(rng));
      const Vec3 dr(normal(rng), normal(rng), normal(rng));
      reported.translation() += sim.robot_noise_mm * dt;
      const Vec3 w = sdk::deg2rad(sim.robot_noise_deg) * dr;
      if (w.norm() > 0) reported.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()) * flange.linear();
    }
    ++out.poses;
    for (int rep = 0; rep < std::max(1, sim.repeats); ++rep) {
      for (std::size_t i = 0; i < ns; ++i) {
        const double r = model_reading_mm(sim.true_flange_beams[i], flange, out.plate);
        if (!std::isfinite(r)) continue;
        if (i < sim.range_near_mm.size() && (r < sim.range_near_mm[i] || r > sim.range_far_mm[i]))
          continue;  // outside the measuring range: the sensor gives no reading
        PlateReading pr;
        pr.base_T_flange = reported;
        pr.sensor = i;
        pr.reading_mm = r + sim.noise_std_mm * normal(rng);
        out.readings.push_back(pr);
      }
    }
  };
  const int steps = std::max(1, sim.tilt_steps);
  auto grid = [](double half, int n, int i) { return n == 1 ? 0.0 : -half + 2.0 * half * i / (n - 1); };
  for (double dz : sim.standoff_offsets_mm)
    for (int ix = 0; ix < steps; ++ix)
      for (int iy = 0; iy < steps; ++iy)
        add_pose(grid(sim.max_tilt_deg, steps, ix), grid(sim.max_tilt_deg, steps, iy), dz, 0, 0);
  for (int ix = 0; ix < sim.slide_steps; ++ix)
    for (int iy = 0; iy < sim.slide_steps; ++iy)
      add_pose(0, 0, 0, grid(sim.slide_mm, sim.slide_steps, ix), grid(sim.slide_mm, sim.slide_steps, iy));
  return out;
}

std::vector<GaugeReading> simulate_gauge_readings(const GaugeSimulation& sim) {
  std::mt19937_64 rng(sim.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<GaugeReading> out;
  for (double x : sim.references_mm)
    for (int rep = 0; rep < sim.repeats; ++rep)
      for (std::size_t i = 0; i < sim.sensors.size(); ++i)
        out.push_back({sim.sensors[i], x,
                       sim.reading_at_zero_mm.at(i) + sim.slope.at(i) * x + sim.noise_std_mm.at(i) * normal(rng)});
  return out;
}

std::string gauge_csv(const std::vector<GaugeReading>& readings) {
  std::string out = "sensor,reference_mm,reading_mm\n";
  for (const auto& r : readings) out += fmt::format("{},{:.6f},{:.6f}\n", r.sensor, r.reference_mm, r.reading_mm);
  return out;
}

}  // namespace mint::calibration
