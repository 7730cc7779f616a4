#include <mint/calibration/snippets.hpp>

#include <mint/sdk/geometry.hpp>

#include <fmt/core.h>

namespace mint::calibration {

std::string offsets_yaml(const std::vector<OffsetFit>& fits, const std::string& source) {
  std::string out = fmt::format(
      "# mint calibrate offsets {}\n"
      "# Paste each sensor's `calibration:` into its `params:`; the sensor then reports\n"
      "#   corrected_mm = offset_mm + gain * reading_mm\n",
      source);
  for (const auto& f : fits)
    out += fmt::format(
        "{}: {{ calibration: {{ offset_mm: {:.6f}, gain: {:.9f} }} }}"
        "   # residual {:.4f} mm RMS, repeatability {:.4f} mm (1 sigma)\n",
        f.sensor, f.offset_mm, f.gain, f.residual_rms_mm, f.repeatability_mm);
  return out;
}

sdk::Pose module_T_sensor_from_beam(const sdk::Pose& F_T_S, const sdk::Pose& nominal_S_T_Si, const sdk::Beam& beam) {
  const sdk::Pose S_T_F = F_T_S.inverse();
  const sdk::Vec3 z_new = (S_T_F.linear() * beam.direction).normalized();
  const sdk::Vec3 z_nom = nominal_S_T_Si.linear().col(2);
  const sdk::Mat3 turn = Eigen::Quaterniond::FromTwoVectors(z_nom, z_new).toRotationMatrix();
  sdk::Pose out = sdk::Pose::Identity();
  out.linear() = turn * nominal_S_T_Si.linear();
  out.translation() = S_T_F * beam.origin_mm;
  return sdk::rigid(out);
}

std::string poses_yaml(const std::vector<std::string>& names, const sdk::Pose& F_T_S,
                       const std::vector<sdk::Pose>& nominal, const PoseFit& fit, const std::string& source) {
  const sdk::KukaPose m = sdk::kuka_from_pose(F_T_S);
  std::string out = fmt::format(
      "# mint calibrate poses {}\n"
      "# Sensor poses S_H_Si in the module frame, for the configured mount (F_H_S)\n"
      "#   mount: {{ xyz_mm: [{:.4f}, {:.4f}, {:.4f}], abc_deg: [{:.4f}, {:.4f}, {:.4f}] }}\n"
      "# Replace each sensor's `pose:` in the module's `sensors:` with the one below.\n"
      "# Fit: {} readings, residual {:.5f} mm RMS; implied tilt accuracy (1 sigma) "
      "{:.5f} deg about x, {:.5f} deg about y.\n"
      "sensors:\n",
      source, m.x_mm, m.y_mm, m.z_mm, m.a_deg, m.b_deg, m.c_deg, fit.readings, fit.residual_rms_mm, fit.tilt_rx_std_deg,
      fit.tilt_ry_std_deg);
  for (std::size_t i = 0; i < names.size(); ++i) {
    const sdk::Pose p = module_T_sensor_from_beam(F_T_S, nominal.at(i), fit.sensors.at(i).fitted);
    const sdk::KukaPose k = sdk::kuka_from_pose(p);
    out += fmt::format(
        "  - {{ name: {}, pose: {{ xyz_mm: [{:.5f}, {:.5f}, {:.5f}], abc_deg: [{:.5f}, "
        "{:.5f}, {:.5f}] }} }}\n",
        names[i], k.x_mm, k.y_mm, k.z_mm, k.a_deg, k.b_deg, k.c_deg);
  }
  out += "# The beams in the flange frame (F_H_Si: origin, direction), independent of the mount:\n";
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& b = fit.sensors[i].fitted;
    out += fmt::format("#   {}: origin_mm [{:.5f}, {:.5f}, {:.5f}], direction [{:.8f}, {:.8f}, {:.8f}]\n", names[i],
                       b.origin_mm.x(), b.origin_mm.y(), b.origin_mm.z(), b.direction.x(), b.direction.y(),
                       b.direction.z());
  }
  return out;
}

}  // namespace mint::calibration
