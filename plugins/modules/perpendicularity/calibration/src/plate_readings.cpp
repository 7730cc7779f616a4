#include <mint/calibration/plate_readings.hpp>

#include <mint/sdk/geometry.hpp>

#include <fmt/core.h>

namespace mint::calibration {

std::vector<PlateReading> plate_readings_from(const sdk::CsvTable& t, const std::vector<std::string>& names) {
  const std::size_t cx = t.column("x_mm"), cy = t.column("y_mm"), cz = t.column("z_mm");
  const std::size_t ca = t.column("a_deg"), cb = t.column("b_deg"), cc = t.column("c_deg");
  const std::size_t cs = t.column("sensor"), cr = t.column("reading_mm");
  std::vector<PlateReading> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.missing(r, cr)) continue;  // no target in the beam
    const std::string& name = t.rows[r][cs];
    std::size_t index = names.size();
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) index = i;
    if (index == names.size()) {
      std::string have;
      for (const auto& n : names) have += (have.empty() ? "" : ", ") + n;
      throw CalibrationError(t.where(r) + ": sensor '" + name + "' is not in the configuration's layout (" + have +
                             ")");
    }
    PlateReading p;
    p.base_T_flange = sdk::pose_from_kuka(
        {t.number(r, cx), t.number(r, cy), t.number(r, cz), t.number(r, ca), t.number(r, cb), t.number(r, cc)});
    p.sensor = index;
    p.reading_mm = t.number(r, cr);
    p.line = t.line_numbers[r];
    out.push_back(p);
  }
  if (out.empty()) throw CalibrationError(t.file + ": no readings");
  return out;
}

std::vector<PlateReading> read_plate_csv(const std::string& path, const std::vector<std::string>& names) {
  return plate_readings_from(sdk::read_csv(path), names);
}

std::string plate_csv(const std::vector<PlateReading>& readings, const std::vector<std::string>& names) {
  std::string out = "x_mm,y_mm,z_mm,a_deg,b_deg,c_deg,sensor,reading_mm\n";
  for (const auto& r : readings) {
    const sdk::KukaPose k = sdk::kuka_from_pose(r.base_T_flange);
    out += fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.6f}\n", k.x_mm, k.y_mm, k.z_mm, k.a_deg,
                       k.b_deg, k.c_deg, names.at(r.sensor), r.reading_mm);
  }
  return out;
}

}  // namespace mint::calibration
