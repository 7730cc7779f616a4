// Levenberg–Marquardt fit of the sensors' beams and the plate (pose_fit.hpp).
#include <mint/calibration/pose_fit.hpp>

#include <mint/sdk/geometry.hpp>

#include <Eigen/Dense>
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mint::calibration {

using sdk::Mat3;
using sdk::Vec3;

double model_reading_mm(const sdk::Beam& b, const sdk::Pose& T, const Plate& plate) {
  const double den = plate.normal.dot(T.linear() * b.direction);
  if (!(den > 1e-6)) return std::numeric_limits<double>::quiet_NaN();
  return (plate.offset_mm - plate.normal.dot(T * b.origin_mm)) / den;
}

namespace {

// Two unit vectors completing v to an orthonormal basis.
std::pair<Vec3, Vec3> tangent_basis(const Vec3& v) {
  const Vec3 seed = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 a = v.cross(seed).normalized();
  return {a, v.cross(a)};
}

// The parameter vector's layout: per sensor lateral (2), zero (0 or 1), direction (2); then the
// plate's normal (2) and offset (1). Directions are updated on the sphere (tangent steps).
struct Layout {
  std::vector<Eigen::Index> lateral, zero, direction;  // first index of each block; zero = −1
  Eigen::Index normal = 0, offset = 0, size = 0;
  Layout(std::size_t sensors, ZeroGauge gauge) {
    Eigen::Index k = 0;
    for (std::size_t i = 0; i < sensors; ++i) {
      lateral.push_back(k);
      k += 2;
      const bool free_zero = gauge == ZeroGauge::first_sensor && i > 0;
      zero.push_back(free_zero ? k : -1);
      if (free_zero) ++k;
      direction.push_back(k);
      k += 2;
    }
    normal = k;
    offset = k + 2;
    size = k + 3;
  }
};

struct State {
  std::vector<Vec3> origin, direction;
  Plate plate;
};

struct Frames {  // fixed for lateral/zero (nominal), current for the directions and normal
  std::vector<std::pair<Vec3, Vec3>> lateral, dir;
  std::vector<Vec3> along;
  std::pair<Vec3, Vec3> normal;
};

Frames frames_of(const std::vector<sdk::Beam>& nominal, const State& s) {
  Frames f;
  for (std::size_t i = 0; i < nominal.size(); ++i) {
    f.lateral.push_back(tangent_basis(nominal[i].direction));
    f.along.push_back(nominal[i].direction);
    f.dir.push_back(tangent_basis(s.direction[i]));
  }
  f.normal = tangent_basis(s.plate.normal);
  return f;
}

State apply_step(const State& s, const Frames& f, const Layout& L, const Eigen::VectorXd& dx) {
  State out = s;
  for (std::size_t i = 0; i < s.origin.size(); ++i) {
    out.origin[i] += dx(L.lateral[i]) * f.lateral[i].first + dx(L.lateral[i] + 1) * f.lateral[i].second;
    if (L.zero[i] >= 0) out.origin[i] += dx(L.zero[i]) * f.along[i];
    out.direction[i] =
        (s.direction[i] + dx(L.direction[i]) * f.dir[i].first + dx(L.direction[i] + 1) * f.dir[i].second).normalized();
  }
  out.plate.normal = (s.plate.normal + dx(L.normal) * f.normal.first + dx(L.normal + 1) * f.normal.second).normalized();
  out.plate.offset_mm = s.plate.offset_mm + dx(L.offset);
  return out;
}

// Residuals (model − measured) and, if J is given, their Jacobian. False: a beam misses the plate.
bool evaluate(const State& s, const Frames& f, const Layout& L, const std::vector<PlateReading>& rd,
              Eigen::VectorXd& res, Eigen::MatrixXd* J) {
  const Eigen::Index m = static_cast<Eigen::Index>(rd.size());
  res.resize(m);
  if (J) J->setZero(m, L.size);
  const Vec3& n = s.plate.normal;
  for (Eigen::Index k = 0; k < m; ++k) {
    const PlateReading& r = rd[static_cast<std::size_t>(k)];
    const std::size_t i = r.sensor;
    const Mat3& R = r.base_T_flange.linear();
    const Vec3& t = r.base_T_flange.translation();
    const Vec3 Rd = R * s.direction[i];
    const Vec3 q = t + R * s.origin[i];  // the beam's origin in BASE
    const double D = n.dot(Rd);
    if (!(D > 1e-6)) return false;
    const double N = s.plate.offset_mm - n.dot(q);
    res(k) = N / D - r.reading_mm;
    if (!J) continue;
    const Vec3 mflange = R.transpose() * n;  // plate normal in the flange frame
    const Vec3 d_origin = -mflange / D;
    const Vec3 d_dir = -N * mflange / (D * D);
    const Vec3 d_normal = -q / D - N * Rd / (D * D);
    (*J)(k, L.lateral[i]) = d_origin.dot(f.lateral[i].first);
    (*J)(k, L.lateral[i] + 1) = d_origin.dot(f.lateral[i].second);
    if (L.zero[i] >= 0) (*J)(k, L.zero[i]) = d_origin.dot(f.along[i]);
    (*J)(k, L.direction[i]) = d_dir.dot(f.dir[i].first);
    (*J)(k, L.direction[i] + 1) = d_dir.dot(f.dir[i].second);
    (*J)(k, L.normal) = d_normal.dot(f.normal.first);
    (*J)(k, L.normal + 1) = d_normal.dot(f.normal.second);
    (*J)(k, L.offset) = 1.0 / D;
  }
  return true;
}

// The plate through the spots the nominal beams give: the starting point of the fit.
Plate initial_plate(const std::vector<sdk::Beam>& beams, const std::vector<PlateReading>& rd) {
  std::vector<Vec3> spots;
  Vec3 mean_dir = Vec3::Zero();
  Vec3 centroid = Vec3::Zero();
  for (const auto& r : rd) {
    const auto& b = beams[r.sensor];
    spots.push_back(r.base_T_flange * b.point_at(r.reading_mm));
    centroid += spots.back();
    mean_dir += r.base_T_flange.linear() * b.direction;
  }
  centroid /= static_cast<double>(spots.size());
  Eigen::MatrixXd P(3, static_cast<Eigen::Index>(spots.size()));
  for (std::size_t k = 0; k < spots.size(); ++k) P.col(static_cast<Eigen::Index>(k)) = spots[k] - centroid;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(P, Eigen::ComputeThinU);
  const auto& sv = svd.singularValues();
  if (!(sv(1) > 1e-6 * std::max(sv(0), 1e-12)))
    throw PoseSetError(
        "the spots of the nominal beams are all on one line in BASE: the plate's "
        "plane is not defined; the data need sensors (or poses) whose spots spread "
        "over the plate in two directions");
  Plate p;
  p.normal = svd.matrixU().col(2);
  if (p.normal.dot(mean_dir) < 0) p.normal = -p.normal;
  p.offset_mm = p.normal.dot(centroid);
  return p;
}

std::string parameter_name(const std::vector<std::string>& names, const Layout& L, Eigen::Index j) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (j == L.lateral[i] || j == L.lateral[i] + 1) return names[i] + " origin across the beam";
    if (j == L.zero[i]) return names[i] + " zero along the beam";
    if (j == L.direction[i] || j == L.direction[i] + 1) return names[i] + " beam direction";
  }
  if (j == L.normal || j == L.normal + 1) return "plate normal";
  return "plate offset";
}

// The largest 1-sigma of a 2x2 covariance block.
double block_std(const Eigen::MatrixXd& C, Eigen::Index at) {
  const Eigen::Matrix2d b = C.block<2, 2>(at, at);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(b);
  return std::sqrt(std::max(0.0, es.eigenvalues().maxCoeff()));
}

// Tilt (about the module's x and y) of the plane through the spots at the stand-off s0, the
// readings being those of a plate square to the module seen by the beams of `truth`, the spots
// computed with `s`. The derivative of this with respect to the parameters at s = truth is the
// sensitivity of the perpendicularity estimate to calibration errors.
Eigen::Vector2d estimated_tilt(const State& truth, const State& s, const Mat3& F_R_S, double s0) {
  const Vec3 z = F_R_S.col(2);
  // Plate square to the module, at s0 from the first sensor's origin along z.
  const double c = z.dot(truth.origin[0]) + s0;
  Eigen::MatrixXd P(3, static_cast<Eigen::Index>(s.origin.size()));
  Vec3 centroid = Vec3::Zero();
  for (std::size_t i = 0; i < s.origin.size(); ++i) {
    const double r = (c - z.dot(truth.origin[i])) / z.dot(truth.direction[i]);
    P.col(static_cast<Eigen::Index>(i)) = s.origin[i] + r * s.direction[i];
    centroid += P.col(static_cast<Eigen::Index>(i));
  }
  centroid /= static_cast<double>(s.origin.size());
  P.colwise() -= centroid;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(P, Eigen::ComputeThinU);
  Vec3 n = F_R_S.transpose() * Vec3(svd.matrixU().col(2));
  if (n.z() < 0) n = -n;
  // n = Ry(θy)·Rx(θx)·e_z (docs/conventions.md)
  return {std::atan2(-n.y(), std::hypot(n.x(), n.z())), std::atan2(n.x(), n.z())};
}

}  // namespace

namespace {

// Rank check on the column-scaled Jacobian (scaling makes mm and radians comparable): the
// smallest relative singular value, or a PoseSetError naming the unknowns the data cannot tell apart.
double check_rank(const Eigen::MatrixXd& Jm, const std::vector<std::string>& names, const Layout& L,
                  double rank_tolerance) {
  Eigen::VectorXd scale = Jm.colwise().norm().transpose();
  for (Eigen::Index j = 0; j < scale.size(); ++j)
    if (!(scale(j) > 0)) scale(j) = 1.0;
  const Eigen::MatrixXd Js = Jm * scale.cwiseInverse().asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const double rel = sv(sv.size() - 1) / sv(0);
  if (!(rel >= rank_tolerance)) {
    const Eigen::VectorXd v = svd.matrixV().col(sv.size() - 1);
    std::vector<std::pair<double, Eigen::Index>> parts;
    for (Eigen::Index j = 0; j < v.size(); ++j) parts.push_back({std::abs(v(j)), j});
    std::sort(parts.rbegin(), parts.rend());
    std::string which;
    std::vector<std::string> seen;
    for (const auto& [w, j] : parts) {
      if (w < 0.2) break;
      const std::string nm = parameter_name(names, L, j);
      if (std::find(seen.begin(), seen.end(), nm) != seen.end()) continue;
      seen.push_back(nm);
      which += (which.empty() ? "" : ", ") + nm;
    }
    throw PoseSetError(
        fmt::format("the poses do not determine all unknowns (relative singular value {:.1e} < {:.0e}): "
                    "the data cannot tell apart changes of {}",
                    rel, rank_tolerance, which));
  }
  return rel;
}

void check_inputs(const std::vector<sdk::Beam>& nominal, const std::vector<PlateReading>& readings, const Layout& L) {
  const std::size_t ns = nominal.size();
  for (const auto& r : readings)
    if (r.sensor >= ns || !std::isfinite(r.reading_mm) || !r.base_T_flange.matrix().allFinite())
      throw CalibrationError("line " + std::to_string(r.line) + ": bad reading or pose");
  if (static_cast<Eigen::Index>(readings.size()) <= L.size)
    throw PoseSetError(
        fmt::format("{} readings for {} unknowns: present the plate at more poses (each pose gives one "
                    "reading per sensor; aim for 10 times the unknowns)",
                    readings.size(), L.size));
}

// Levenberg-Marquardt from `s`: at the end `s`, `f`, `res` and `J` are the minimum's; returns the
// cost and counts the iterations into `out`. Throws PoseSetError when it does not converge.
double minimise(State& s, Frames& f, Eigen::VectorXd& res, Eigen::MatrixXd& J, const std::vector<sdk::Beam>& nominal,
                const Layout& L, const std::vector<PlateReading>& readings, const PoseFitOptions& opt, PoseFit& out) {
  double cost = res.squaredNorm();
  double lambda = 1e-3;
  for (out.iterations = 0; out.iterations < opt.max_iterations; ++out.iterations) {
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * res;
    bool accepted = false;
    Eigen::VectorXd dx;
    for (int tries = 0; tries < 20 && !accepted; ++tries) {
      Eigen::MatrixXd A = H;
      A.diagonal() += lambda * H.diagonal().cwiseMax(1e-12);
      dx = A.ldlt().solve(-g);
      const State trial = apply_step(s, f, L, dx);
      Eigen::VectorXd tres;
      if (evaluate(trial, frames_of(nominal, trial), L, readings, tres, nullptr) && tres.squaredNorm() < cost) {
        s = trial;
        cost = tres.squaredNorm();
        lambda = std::max(lambda * 0.3, 1e-12);
        accepted = true;
      } else {
        lambda *= 10.0;
      }
    }
    f = frames_of(nominal, s);
    evaluate(s, f, L, readings, res, &J);
    if (!accepted || dx.norm() < 1e-12 * (1.0 + s.plate.offset_mm)) {
      out.converged = true;  // no step lowers the cost any more: at the minimum (to round-off)
      break;
    }
  }
  if (!out.converged)
    throw PoseSetError(
        fmt::format("the fit did not converge in {} iterations (residual RMS {:.4f} "
                    "mm): check the data's sensor names, units and pose order",
                    opt.max_iterations, std::sqrt(cost / static_cast<double>(res.size()))));
  return cost;
}

// One sensor's fitted pose, its residuals and its standard deviations from the covariance C.
SensorPoseFit sensor_result(std::size_t i, const std::vector<sdk::Beam>& nominal, const State& s,
                            const Eigen::VectorXd& res, const std::vector<PlateReading>& readings,
                            const Eigen::MatrixXd& C, const Layout& L) {
  SensorPoseFit sf;
  sf.nominal = nominal[i];
  sf.fitted = {s.origin[i], s.direction[i]};
  double sum2 = 0;
  for (Eigen::Index k = 0; k < res.size(); ++k) {
    if (readings[static_cast<std::size_t>(k)].sensor != i) continue;
    ++sf.readings;
    sum2 += res(k) * res(k);
    if (std::abs(res(k)) > sf.max_abs_residual_mm) {
      sf.max_abs_residual_mm = std::abs(res(k));
      sf.worst_line = readings[static_cast<std::size_t>(k)].line;
    }
  }
  sf.residual_rms_mm = sf.readings ? std::sqrt(sum2 / static_cast<double>(sf.readings)) : 0.0;
  sf.direction_std_deg = sdk::rad2deg(block_std(C, L.direction[i]));
  sf.lateral_std_mm = block_std(C, L.lateral[i]);
  sf.zero_fixed = L.zero[i] < 0;
  sf.zero_std_mm = sf.zero_fixed ? 0.0 : std::sqrt(std::max(0.0, C(L.zero[i], L.zero[i])));
  const Vec3 dn = nominal[i].direction.normalized();
  sf.direction_change_deg = sdk::rad2deg(std::acos(std::clamp(dn.dot(s.direction[i]), -1.0, 1.0)));
  const Vec3 delta = s.origin[i] - nominal[i].origin_mm;
  sf.zero_change_mm = delta.dot(dn);
  sf.lateral_change_mm = (delta - sf.zero_change_mm * dn).norm();
  return sf;
}

// Propagates the parameter covariance C to the module's tilt estimate (numerical derivative).
void tilt_std(const State& s, const Frames& f, const Layout& L, const std::vector<PlateReading>& readings,
              const Eigen::MatrixXd& C, const PoseFitOptions& opt, PoseFit& out) {
  double s0 = 0;
  for (const auto& r : readings) s0 += r.reading_mm;
  s0 /= static_cast<double>(readings.size());
  const Eigen::Vector2d t0 = estimated_tilt(s, s, opt.flange_R_module, s0);
  Eigen::MatrixXd G(2, L.size);
  for (Eigen::Index j = 0; j < L.size; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd dx = Eigen::VectorXd::Zero(L.size);
    dx(j) = h;
    G.col(j) = (estimated_tilt(s, apply_step(s, f, L, dx), opt.flange_R_module, s0) - t0) / h;
  }
  const Eigen::Matrix2d Ct = G * C * G.transpose();
  out.tilt_rx_std_deg = sdk::rad2deg(std::sqrt(std::max(0.0, Ct(0, 0))));
  out.tilt_ry_std_deg = sdk::rad2deg(std::sqrt(std::max(0.0, Ct(1, 1))));
}

}  // namespace

PoseFit fit_sensor_poses(const std::vector<std::string>& names, const std::vector<sdk::Beam>& nominal,
                         const std::vector<PlateReading>& readings, const PoseFitOptions& opt) {
  const std::size_t ns = nominal.size();
  if (ns == 0 || names.size() != ns)
    throw CalibrationError("fit_sensor_poses: no sensors, or names and beams differ in number");
  const Layout L(ns, opt.zeros);
  check_inputs(nominal, readings, L);

  State s;
  for (const auto& b : nominal) {
    s.origin.push_back(b.origin_mm);
    s.direction.push_back(b.direction.normalized());
  }
  s.plate = initial_plate(nominal, readings);

  PoseFit out;
  out.readings = readings.size();
  out.parameters = static_cast<std::size_t>(L.size);

  Eigen::VectorXd res;
  Eigen::MatrixXd J;
  Frames f = frames_of(nominal, s);
  if (!evaluate(s, f, L, readings, res, &J))
    throw PoseSetError(
        "with the nominal poses a beam runs parallel to the plate or away from it: "
        "check that the configuration's layout matches the data's sensors");
  check_rank(J, names, L, opt.rank_tolerance);
  const double cost = minimise(s, f, res, J, nominal, L, readings, opt, out);
  out.relative_singular_min = check_rank(J, names, L, opt.rank_tolerance);

  const double dof = static_cast<double>(readings.size()) - static_cast<double>(L.size);
  out.residual_rms_mm = std::sqrt(cost / dof);
  out.sigma_mm = std::max(out.residual_rms_mm, opt.noise_std_mm);
  const Eigen::MatrixXd C =
      out.sigma_mm * out.sigma_mm * (J.transpose() * J).ldlt().solve(Eigen::MatrixXd::Identity(L.size, L.size));
  out.plate = s.plate;
  for (std::size_t i = 0; i < ns; ++i) out.sensors.push_back(sensor_result(i, nominal, s, res, readings, C, L));
  tilt_std(s, f, L, readings, C, opt, out);
  return out;
}

}  // namespace mint::calibration
