#include "surface_models.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mint::surface_fit {

namespace {

using sdk::Vec3;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec4 = Eigen::Vector4d;
using Mat4 = Eigen::Matrix4d;

// Eigenvalues below this fraction of the largest are directions the spots do not determine.
constexpr double kNullRatio = 1e-10;
// A null direction whose slope at D is below this (relative, scaled coordinates) leaves the
// normal at D alone.
constexpr double kNullSlope = 1e-6;

bool finite_positive(double v) { return std::isfinite(v) && v > 0.0; }

// --- Linear models: z = phi(u, w) . p in coordinates scaled by L (columns of one size).
struct LinearSystem {
  int columns = 3;
  double scale_mm = 1.0;
  Mat6 normal = Mat6::Identity();  // sum w phi phi^T (unused columns: identity, so they solve to 0)
  Vec6 rhs = Vec6::Zero();
};

Vec6 basis(double u, double w) {
  Vec6 phi;
  phi << 1.0, u, w, u * u, u * w, w * w;
  return phi;
}

LinearSystem build(int columns, std::span<const Vec3> spots, std::span<const double> heights_mm,
                   std::span<const double> std_mm, const Vec3& drill) {
  LinearSystem s;
  s.columns = columns;
  for (const Vec3& p : spots) s.scale_mm = std::max(s.scale_mm, std::hypot(p.x() - drill.x(), p.y() - drill.y()));
  s.normal.topLeftCorner(columns, columns).setZero();
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const Vec6 phi = basis((spots[i].x() - drill.x()) / s.scale_mm, (spots[i].y() - drill.y()) / s.scale_mm);
    const double weight = std_mm.empty() ? 1.0 : 1.0 / (std_mm[i] * std_mm[i]);
    s.normal.topLeftCorner(columns, columns) += weight * phi.head(columns) * phi.head(columns).transpose();
    s.rhs.head(columns) += weight * heights_mm[i] * phi.head(columns);
  }
  return s;
}

struct LinearSolution {
  bool determined = false;
  Vec6 p = Vec6::Zero();
  Eigen::Matrix2d slope_cov = Eigen::Matrix2d::Zero();  // of (b, c) in scaled coordinates
};

// The pseudo-inverse over the directions the spots determine; undetermined when a direction they
// do not determine moves the surface at D (changes a, b or c: its height or its slope there).
template <int N>
LinearSolution solve_n(const Eigen::Matrix<double, N, N>& normal, const Eigen::Matrix<double, N, 1>& rhs) {
  LinearSolution out;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> eig;
  if constexpr (N == 3) {
    eig.computeDirect(normal);  // closed form: the plane, every tick
  } else {
    eig.compute(normal);
  }
  if (eig.info() != Eigen::Success) return out;
  const double largest = eig.eigenvalues().maxCoeff();
  if (!finite_positive(largest)) return out;
  Eigen::Matrix<double, N, N> pinv = Eigen::Matrix<double, N, N>::Zero();
  for (int k = 0; k < N; ++k) {
    const Eigen::Matrix<double, N, 1> v = eig.eigenvectors().col(k);
    const double lambda = eig.eigenvalues()(k);
    if (lambda > kNullRatio * largest) {
      pinv += v * v.transpose() / lambda;
    } else if (std::abs(v(0)) > kNullSlope || std::abs(v(1)) > kNullSlope || std::abs(v(2)) > kNullSlope) {
      return out;  // it moves the surface's height or slope at D
    }
  }
  out.p.head<N>() = pinv * rhs;
  out.slope_cov = pinv.template block<2, 2>(1, 1);
  out.determined = out.p.allFinite();
  return out;
}

LinearSolution solve(const LinearSystem& s) {
  if (s.columns == 3) return solve_n<3>(s.normal.topLeftCorner<3, 3>(), s.rhs.head<3>());
  return solve_n<6>(s.normal, s.rhs);
}

// The tilt of the normal (-b, -c, 1) and its first-order deviation from cov(b, c).
void tilt_std(double b, double c, const Eigen::Matrix2d& cov_bc, SurfaceFit& out) {
  const double q = 1.0 + b * b, r = q + c * c;
  const Eigen::Vector2d d_ry(-1.0 / q, 0.0);
  const Eigen::Vector2d d_rx(-c * b / (std::sqrt(q) * r), std::sqrt(q) / r);
  out.tilt_ry_std_rad = std::sqrt(std::max(0.0, d_ry.dot(cov_bc * d_ry)));
  out.tilt_rx_std_rad = std::sqrt(std::max(0.0, d_rx.dot(cov_bc * d_rx)));
}

SurfaceFit fit_linear(int columns, std::span<const Vec3> spots, std::span<const double> heights_mm,
                      std::span<const double> std_mm, const Vec3& drill) {
  SurfaceFit out;
  const LinearSystem s = build(columns, spots, heights_mm, std_mm, drill);
  const LinearSolution sol = solve(s);
  if (!sol.determined) {
    out.why = "the spots do not determine the normal at the drilling point";
    return out;
  }
  const double b = sol.p(1) / s.scale_mm, c = sol.p(2) / s.scale_mm;
  out.point_mm = Vec3(drill.x(), drill.y(), sol.p(0));
  out.normal = Vec3(-b, -c, 1.0).normalized();
  double sum_sq = 0.0;
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const Vec6 phi = basis((spots[i].x() - drill.x()) / s.scale_mm, (spots[i].y() - drill.y()) / s.scale_mm);
    const double e = heights_mm[i] - phi.head(columns).dot(sol.p.head(columns));
    sum_sq += e * e;
  }
  out.rms_residual_mm = std::sqrt(sum_sq / static_cast<double>(spots.size()));
  if (!std_mm.empty()) tilt_std(b, c, sol.slope_cov / (s.scale_mm * s.scale_mm), out);
  out.ok = true;
  return out;
}

// --- Sphere and cylinder: Gauss-Newton on x = (tx, ty, h, k).
struct Implicit {
  const ModelSpec& m;
  const Vec3& drill;

  static Vec3 normal(double tx, double ty) {
    return {std::sin(ty) * std::cos(tx), -std::sin(tx), std::cos(ty) * std::cos(tx)};
  }
  // What every spot's residual needs at x, computed once per iteration: the normal, the axis
  // made perpendicular to it (cylinder), their derivatives in tx and ty, and Q.
  struct At {
    double k = 0;
    Vec3 q, n, n_tx, n_ty, a = Vec3::Zero(), a_tx = Vec3::Zero(), a_ty = Vec3::Zero();
  };
  At at(const Vec4& x) const {
    At f;
    const double ct = std::cos(x(0)), st = std::sin(x(0)), cy = std::cos(x(1)), sy = std::sin(x(1));
    f.k = x(3);
    f.q = Vec3(drill.x(), drill.y(), x(2));
    f.n = Vec3(sy * ct, -st, cy * ct);
    f.n_tx = Vec3(-sy * st, -ct, -cy * st);
    f.n_ty = Vec3(cy * ct, 0.0, -sy * ct);
    if (m.model == Model::cylinder) {
      const Vec3 mv = m.axis - m.axis.dot(f.n) * f.n;
      const double len = mv.norm();
      f.a = mv / len;
      const Vec3 m_tx = -m.axis.dot(f.n_tx) * f.n - m.axis.dot(f.n) * f.n_tx;
      const Vec3 m_ty = -m.axis.dot(f.n_ty) * f.n - m.axis.dot(f.n) * f.n_ty;
      f.a_tx = (m_tx - f.a * f.a.dot(m_tx)) / len;
      f.a_ty = (m_ty - f.a * f.a.dot(m_ty)) / len;
    }
    return f;
  }
  // Residual of spot p and its gradient in x (the sphere's a is zero: nothing is taken across).
  static double residual(const At& f, const Vec3& p, Vec4* grad) {
    const Vec3 v = p - f.q;
    const double av = f.a.dot(v);
    const double g = v.squaredNorm() - av * av;  // |v across the axis|^2 (sphere: all of v)
    if (grad) {
      (*grad)(0) = v.dot(f.n_tx) + f.k * av * f.a_tx.dot(v);
      (*grad)(1) = v.dot(f.n_ty) + f.k * av * f.a_ty.dot(v);
      (*grad)(2) = -f.n.z() + f.k * (v.z() - av * f.a.z());
      (*grad)(3) = -0.5 * g;
    }
    return v.dot(f.n) - 0.5 * f.k * g;
  }
};

SurfaceFit fit_implicit(const ModelSpec& m, std::span<const Vec3> spots, std::span<const double> std_mm,
                        const Vec3& drill) {
  SurfaceFit out;
  // Start: the plane through the heights less what the curvature predicts at no tilt.
  std::array<double, sdk::kMaxSensors> corrected{};
  const double k0 = m.curvature_known ? m.curvature_per_mm : 0.0;
  const Vec3 a0 = m.model == Model::cylinder ? m.axis : Vec3::Zero();
  for (std::size_t i = 0; i < spots.size(); ++i) {
    const Vec3 uv(spots[i].x() - drill.x(), spots[i].y() - drill.y(), 0.0);
    corrected[i] = spots[i].z() - 0.5 * k0 * (uv.squaredNorm() - uv.dot(a0) * uv.dot(a0));
  }
  const SurfaceFit start = fit_linear(3, spots, {corrected.data(), spots.size()}, std_mm, drill);
  if (!start.ok) {
    out.why = start.why;
    return out;
  }
  Vec4 x;
  x << std::atan2(-start.normal.y(), std::hypot(start.normal.x(), start.normal.z())),
      std::atan2(start.normal.x(), start.normal.z()), start.point_mm.z(), k0;
  const int unknowns = m.curvature_known ? 3 : 4;
  const Implicit f{m, drill};
  Mat4 jtj = Mat4::Identity();
  bool converged = false;
  for (int iter = 0; iter < 30 && !converged; ++iter) {
    jtj = Mat4::Zero();
    Vec4 jtr = Vec4::Zero();
    const Implicit::At here = f.at(x);
    for (std::size_t i = 0; i < spots.size(); ++i) {
      Vec4 g;
      const double r = Implicit::residual(here, spots[i], &g);
      const double w = std_mm.empty() ? 1.0 : 1.0 / (std_mm[i] * std_mm[i]);
      for (int k = unknowns; k < 4; ++k) g(k) = 0.0;
      jtj += w * g * g.transpose();
      jtr += w * r * g;
    }
    for (int k = unknowns; k < 4; ++k) jtj(k, k) = 1.0;
    const Vec4 step = jtj.ldlt().solve(-jtr);
    if (!step.allFinite()) break;
    x += step;
    converged = step.head(2).norm() < 1e-15 && std::abs(step(2)) < 1e-12 && std::abs(step(3)) < 1e-15;
    if (iter >= 2 && step.head(2).norm() < 1e-13 && std::abs(step(2)) < 1e-10) converged = true;
  }
  if (!converged || !x.allFinite() || std::abs(x(0)) >= M_PI / 2 || std::abs(x(1)) >= M_PI / 2) {
    out.why = "the fit did not converge";
    return out;
  }
  double sum_sq = 0.0;
  const Implicit::At final_at = f.at(x);
  for (const Vec3& p : spots) {
    const double r = Implicit::residual(final_at, p, nullptr);
    sum_sq += r * r;
  }
  out.point_mm = Vec3(drill.x(), drill.y(), x(2));
  out.normal = Implicit::normal(x(0), x(1));
  out.curvature_per_mm = x(3);
  out.rms_residual_mm = std::sqrt(sum_sq / static_cast<double>(spots.size()));
  if (!std_mm.empty()) {
    const Mat4 cov = jtj.inverse();
    out.tilt_rx_std_rad = std::sqrt(std::max(0.0, cov(0, 0)));
    out.tilt_ry_std_rad = std::sqrt(std::max(0.0, cov(1, 1)));
  }
  out.ok = true;
  return out;
}

}  // namespace

std::size_t spots_needed(const ModelSpec& m) {
  switch (m.model) {
    case Model::plane: return 3;
    case Model::quadric: return 6;
    case Model::sphere:
    case Model::cylinder: return m.curvature_known ? 3 : 4;
  }
  return 3;
}

SurfaceFit fit_surface(const ModelSpec& m, std::span<const Vec3> spots, std::span<const double> height_std_mm,
                       const Vec3& drill) noexcept {
  SurfaceFit out;
  if (spots.size() < spots_needed(m) || spots.size() > sdk::kMaxSensors) {
    out.why = "too few spots for the model";
    return out;
  }
  std::array<double, sdk::kMaxSensors> z{};
  for (std::size_t i = 0; i < spots.size(); ++i) z[i] = spots[i].z();
  const std::span<const double> heights(z.data(), spots.size());
  switch (m.model) {
    case Model::plane: return fit_linear(3, spots, heights, height_std_mm, drill);
    case Model::quadric: return fit_linear(6, spots, heights, height_std_mm, drill);
    case Model::sphere:
    case Model::cylinder: return fit_implicit(m, spots, height_std_mm, drill);
  }
  return out;
}

bool normal_determined(const ModelSpec& m, std::span<const Vec3> spots, const Vec3& drill, const char** why) noexcept {
  const int columns = m.model == Model::quadric ? 6 : 3;
  std::array<double, sdk::kMaxSensors> zero{};
  const LinearSystem s = build(columns, spots, {zero.data(), spots.size()}, {}, drill);
  if (solve(s).determined) return true;
  if (why)
    *why = m.model == Model::quadric
               ? "the spots lie on one conic (six on one circle, say): the skin's mean curvature does not show in "
                 "them, so neither the normal at the drilling point nor the skin's height there is known (at the "
                 "circle's centre the normal is, the height is not); add a sensor off the circle, or give the "
                 "part's radius (model: sphere or cylinder)"
               : "the spots are collinear: they do not determine a normal";
  return false;
}

}  // namespace mint::surface_fit
