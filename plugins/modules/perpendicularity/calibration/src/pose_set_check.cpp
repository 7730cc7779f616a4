#include <mint/calibration/pose_set_check.hpp>

#include <mint/sdk/geometry.hpp>

#include <Eigen/Dense>
#include <fmt/core.h>

#include <cmath>

namespace mint::calibration {

namespace {

std::string axis_words(const sdk::Vec3& a) {
  return fmt::format("({:.2f}, {:.2f}, {:.2f}) of the module frame", a.x(), a.y(), a.z());
}

}  // namespace

PoseSetReport check_pose_set(const std::vector<std::string>& names, const std::vector<PlateReading>& readings,
                             const sdk::Mat3& F_R_S, const PoseSetLimits& lim) {
  PoseSetReport rep;
  const std::size_t ns = names.size();
  rep.readings_per_sensor.assign(ns, 0);
  std::vector<double> sum(ns, 0), sum2(ns, 0);
  for (const auto& r : readings) {
    if (r.sensor >= ns) continue;
    rep.readings_per_sensor[r.sensor]++;
    sum[r.sensor] += r.reading_mm;
    sum2[r.sensor] += r.reading_mm * r.reading_mm;
  }
  for (std::size_t i = 0; i < ns; ++i) {
    const double n = static_cast<double>(rep.readings_per_sensor[i]);
    const double var = n > 1 ? (sum2[i] - sum[i] * sum[i] / n) / (n - 1) : 0.0;
    rep.standoff_spread_mm.push_back(std::sqrt(std::max(0.0, var)));
    if (rep.readings_per_sensor[i] < lim.min_readings_per_sensor)
      rep.problems.push_back(
          fmt::format("{} has {} readings on the plate (at least {}): add poses where its spot is on the "
                      "plate and inside its measuring range",
                      names[i], rep.readings_per_sensor[i], lim.min_readings_per_sensor));
    else if (rep.standoff_spread_mm.back() < lim.min_standoff_spread_mm)
      rep.problems.push_back(
          fmt::format("{}'s readings spread by only {:.2f} mm (1 sigma, at least {:.1f}): present the plate "
                      "at several stand-off distances too (e.g. near, middle and far of the measuring "
                      "range), at each of the tilts",
                      names[i], rep.standoff_spread_mm.back(), lim.min_standoff_spread_mm));
  }

  // Distinct orientations, and their tilts as rotation vectors (module frame) relative to the
  // first orientation, centred.
  std::vector<sdk::Mat3> distinct;
  for (const auto& r : readings) {
    const sdk::Mat3& R = r.base_T_flange.linear();
    bool known = false;
    for (const auto& D : distinct)
      if (sdk::rad2deg(sdk::rotation_angle_rad(D.transpose() * R)) < lim.distinct_orientation_deg) {
        known = true;
        break;
      }
    if (!known) distinct.push_back(R);
  }
  rep.orientations = distinct.size();
  if (rep.orientations < lim.min_orientations)
    rep.problems.push_back(
        fmt::format("{} distinct orientation(s) (at least {}): tilt the module against the plate, e.g. a "
                    "grid of -10, -5, 0, 5, 10 deg about the module's x and y axes",
                    rep.orientations, lim.min_orientations));

  if (!distinct.empty()) {
    std::vector<Eigen::Vector2d> tilts;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& R : distinct) {
      const Eigen::AngleAxisd aa(distinct.front().transpose() * R);  // flange frame
      const sdk::Vec3 v = F_R_S.transpose() * (aa.angle() * aa.axis());
      tilts.push_back(v.head<2>());
      mean += tilts.back();
    }
    mean /= static_cast<double>(tilts.size());
    Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
    for (const auto& t : tilts) cov += (t - mean) * (t - mean).transpose();
    cov /= static_cast<double>(tilts.size());
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(cov);
    rep.tilt_spread_minor_deg = sdk::rad2deg(std::sqrt(std::max(0.0, es.eigenvalues()(0))));
    rep.tilt_spread_major_deg = sdk::rad2deg(std::sqrt(std::max(0.0, es.eigenvalues()(1))));
    const Eigen::Vector2d minor = es.eigenvectors().col(0);
    rep.minor_axis_module = sdk::Vec3(minor.x(), minor.y(), 0.0);
    if (rep.orientations >= 2 && rep.tilt_spread_major_deg < lim.min_tilt_spread_deg)
      rep.problems.push_back(
          fmt::format("the orientations tilt the module by only {:.2f} deg (1 sigma, at least {:.1f}; turns "
                      "about the beams do not count): add tilts of 5 to 15 deg about the module's x and y "
                      "axes",
                      rep.tilt_spread_major_deg, lim.min_tilt_spread_deg));
    else if (rep.orientations >= 2 && rep.tilt_spread_minor_deg < lim.min_tilt_spread_deg)
      rep.problems.push_back(
          fmt::format("the tilts are all about one axis (spread {:.2f} deg about it, {:.2f} deg across it): "
                      "add poses tilted about the axis {}",
                      rep.tilt_spread_major_deg, rep.tilt_spread_minor_deg, axis_words(rep.minor_axis_module)));
  }
  return rep;
}

}  // namespace mint::calibration
