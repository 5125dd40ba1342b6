// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/local_quadric.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace powercrust::internal {
namespace {

Eigen::Matrix<double, 6, 1> monomials(double u, double v) {
  Eigen::Matrix<double, 6, 1> m;
  m << 1.0, u, v, u * u, u * v, v * v;
  return m;
}

}  // namespace

LocalQuadric fit_quadric(const std::vector<Point>& samples, const std::vector<Index>& subset) {
  LocalQuadric q;
  if (subset.size() < 7) return q;
  for (Index i : subset) q.centre += samples[i];
  q.centre /= double(subset.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (Index i : subset) cov += (samples[i] - q.centre) * (samples[i] - q.centre).transpose();
  q.frame = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors();
  // Coordinates scaled by the spread, so that the normal equations of the
  // 6 monomials stay well conditioned at any unit.
  const double scale = std::sqrt(cov.trace() / double(subset.size()));
  if (!(scale > 0)) return q;
  q.scale = scale;
  Eigen::Matrix<double, 6, 6> ata = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> atz = Eigen::Matrix<double, 6, 1>::Zero();
  double zz = 0;
  for (Index i : subset) {
    const Point local = q.frame.transpose() * (samples[i] - q.centre) / scale;
    const auto m = monomials(local.y(), local.z());
    ata += m * m.transpose();
    atz += m * local.x();
    zz += local.x() * local.x();
  }
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(ata);
  if (solver.info() != Eigen::Success) return q;
  q.coefficients = solver.solve(atz);
  // Residual sum of squares = z.z - c.(A^T z) at the least-squares solution.
  const double rss = std::max(0.0, zz - q.coefficients.dot(atz));
  q.rms_residual = scale * std::sqrt(rss / double(subset.size() - 6));
  q.valid = true;
  return q;
}

Point project(const LocalQuadric& q, const Point& p) {
  if (!q.valid) return p;
  const Point local = q.frame.transpose() * (p - q.centre) / q.scale;
  const double h = q.coefficients.dot(monomials(local.y(), local.z()));
  return q.centre + q.scale * (q.frame * Point(h, local.y(), local.z()));
}

}  // namespace powercrust::internal
