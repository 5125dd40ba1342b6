// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/edge_sides.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace powercrust::internal {
namespace {

// Faces meeting at more than 30 degrees count as two sides; a smooth
// surface turns by less than that across a neighbourhood of 100 samples
// unless it is sampled far too sparsely for its curvature.
const double kSideCos = std::cos(30.0 * M_PI / 180.0);
// The bilateral weight of a neighbour's normal falls off over the same
// angle. Measured on a 20k cube under noise of 0.2% of the diagonal
// (test_edge_sides.cpp): of the samples within 1.5 spacings of an edge,
// 30% have a principal normal within 20 degrees of a face's, 61% after
// three passes, and their sides leave out 97% of the other face's
// neighbours; away from the edges the sides keep 99.99% of them.
const double kBandwidth = 1.0 - kSideCos;

}  // namespace

Point principal_normal(const std::vector<Point>& samples, const std::vector<Index>& nearest,
                       unsigned count) {
  const std::size_t m = std::min<std::size_t>(count, nearest.size());
  Point centre = Point::Zero();
  for (std::size_t k = 0; k < m; ++k) centre += samples[nearest[k]];
  centre /= double(m);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < m; ++k) {
    const Point d = samples[nearest[k]] - centre;
    cov += d * d.transpose();
  }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0);
}

Point bilateral_normal(const std::vector<Point>& normals, const std::vector<Index>& nearest,
                       unsigned count) {
  const Point& own = normals[nearest[0]];
  const std::size_t m = std::min<std::size_t>(count, nearest.size());
  Point sum = Point::Zero();
  for (std::size_t k = 0; k < m; ++k) {
    const Point& n = normals[nearest[k]];
    const double dot = own.dot(n);
    const double gap = (1.0 - std::abs(dot)) / kBandwidth;
    sum += (dot < 0 ? -1.0 : 1.0) * std::exp(-gap * gap) * n;
  }
  const double norm = sum.norm();
  return norm > 0 ? Point(sum / norm) : own;
}

std::vector<Index> same_side(const std::vector<Index>& nearest, const std::vector<Point>& normals) {
  const Point& own = normals[nearest[0]];
  std::vector<Index> side;
  side.reserve(nearest.size());
  for (Index j : nearest)
    if (std::abs(own.dot(normals[j])) >= kSideCos) side.push_back(j);
  return side;
}

}  // namespace powercrust::internal
