#include <mint/plane_math/plane_fit.hpp>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mint::plane_math {

bool fit_plane(std::span<const sdk::Vec3> points, PlaneFitResult& out) {
  if (points.size() < 3) return false;
  sdk::Vec3 centroid = sdk::Vec3::Zero();
  for (const auto& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  sdk::Mat3 cov = sdk::Mat3::Zero();
  for (const auto& p : points) {
    const sdk::Vec3 d = p - centroid;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(points.size());
  if (!cov.allFinite()) return false;
  // Fixed 3x3 size: Eigen keeps everything on the stack. The iterative solver (not
  // computeDirect) keeps the small eigenvector accurate when two eigenvalues are far apart.
  const Eigen::SelfAdjointEigenSolver<sdk::Mat3> solver(cov);
  if (solver.info() != Eigen::Success) return false;
  const sdk::Vec3& lambda = solver.eigenvalues();  // ascending
  out.centroid = centroid;
  out.normal = solver.eigenvectors().col(0).normalized();
  out.rms_residual_mm = std::sqrt(std::max(lambda(0), 0.0));
  out.spread_ratio = lambda(2) > 0.0 ? std::sqrt(std::max(lambda(1), 0.0) / lambda(2)) : 0.0;
  return true;
}

}  // namespace mint::plane_math
