#include <mint/calibration/offsets.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mint::calibration {

std::vector<GaugeReading> gauge_readings_from(const sdk::CsvTable& t) {
  const std::size_t cs = t.column("sensor");
  const std::size_t cx = t.column("reference_mm");
  const std::size_t cy = t.column("reading_mm");
  std::vector<GaugeReading> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.missing(r, cy)) continue;  // no reading (out of range): nothing to fit
    if (t.rows[r][cs].empty()) throw CalibrationError(t.where(r) + ": empty sensor name");
    out.push_back({t.rows[r][cs], t.number(r, cx), t.number(r, cy)});
  }
  if (out.empty()) throw CalibrationError(t.file + ": no readings");
  return out;
}

std::vector<GaugeReading> read_gauge_csv(const std::string& path) { return gauge_readings_from(sdk::read_csv(path)); }

namespace {

OffsetFit fit_one(const std::string& name, const std::vector<const GaugeReading*>& rows) {
  OffsetFit f;
  f.sensor = name;
  f.readings = rows.size();
  std::map<double, std::vector<double>> by_reference;
  for (const auto* r : rows) by_reference[r->reference_mm].push_back(r->reading_mm);
  f.references = by_reference.size();
  if (f.references < 2)
    throw CalibrationError("sensor " + name + ": readings at " + std::to_string(f.references) +
                           " reference distance(s); a gain needs at least two different gauge "
                           "stacks (better: five or more spread over the measuring range)");
  if (f.readings < 3)
    throw CalibrationError("sensor " + name + ": " + std::to_string(f.readings) +
                           " readings; at least three are needed to see a residual");

  // Least squares y = a + b·x, centred for conditioning.
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd A(n, 2);
  Eigen::VectorXd y(n);
  double x_mean = 0;
  for (const auto* r : rows) x_mean += r->reference_mm;
  x_mean /= static_cast<double>(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = rows[static_cast<std::size_t>(i)]->reference_mm - x_mean;
    y(i) = rows[static_cast<std::size_t>(i)]->reading_mm;
  }
  const Eigen::Vector2d ab = A.colPivHouseholderQr().solve(y);
  f.slope = ab(1);
  f.reading_at_zero_mm = ab(0) - ab(1) * x_mean;
  if (!(std::abs(f.slope) > 1e-6) || !std::isfinite(f.slope))
    throw CalibrationError("sensor " + name +
                           ": the readings do not change with the reference "
                           "distance (slope " +
                           std::to_string(f.slope) + ")");
  f.gain = 1.0 / f.slope;
  f.offset_mm = -f.reading_at_zero_mm / f.slope;

  double sum2 = 0;
  for (const auto* r : rows) {
    const double e = f.offset_mm + f.gain * r->reading_mm - r->reference_mm;
    sum2 += e * e;
    f.max_abs_residual_mm = std::max(f.max_abs_residual_mm, std::abs(e));
  }
  // Two parameters fitted: n − 2 degrees of freedom.
  f.residual_rms_mm = n > 2 ? std::sqrt(sum2 / static_cast<double>(n - 2)) : 0.0;

  double pooled = 0;
  std::size_t dof = 0;
  for (const auto& [x, ys] : by_reference) {
    if (ys.size() < 2) continue;
    double m = 0;
    for (double v : ys) m += v;
    m /= static_cast<double>(ys.size());
    for (double v : ys) pooled += (v - m) * (v - m);
    dof += ys.size() - 1;
  }
  f.repeatability_dof = dof;
  f.repeatability_mm = dof > 0 ? std::abs(f.gain) * std::sqrt(pooled / static_cast<double>(dof))
                               : std::numeric_limits<double>::quiet_NaN();
  // Lack of fit: with a straight line the residual RMS is about the repeatability; twice that
  // (and more than a micrometre) means the line does not describe the sensor.
  f.nonlinear_warning = dof > 0 && f.residual_rms_mm > 2.0 * f.repeatability_mm && f.residual_rms_mm > 1e-3;
  return f;
}

}  // namespace

std::vector<OffsetFit> fit_offsets(const std::vector<GaugeReading>& readings) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const GaugeReading*>> by_sensor;
  for (const auto& r : readings) {
    if (!by_sensor.count(r.sensor)) order.push_back(r.sensor);
    by_sensor[r.sensor].push_back(&r);
  }
  if (order.empty()) throw CalibrationError("no gauge readings");
  std::vector<OffsetFit> out;
  for (const auto& name : order) out.push_back(fit_one(name, by_sensor[name]));
  return out;
}

}  // namespace mint::calibration
