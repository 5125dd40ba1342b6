// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/edge_sides.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace powercrust::internal {
namespace {

// The bilateral weight of a neighbour's normal falls off over the same
// angle. Measured on a 20k cube under noise of 0.2% of the diagonal
// (test_edge_sides.cpp): of the samples within 1.5 spacings of an edge,
// 30% have a principal normal within 20 degrees of a face's, 61% after
// three passes, and their sides leave out 97% of the other face's
// neighbours; away from the edges the sides keep 99.99% of them.
const double kBandwidth = 1.0 - kSideCos;
// The heights of a sheet's samples along the normal fill their range
// densely (noise, curvature); those of the two faces of a thin part stand
// apart by its thickness. Split at the widest gap between heights where it
// exceeds this many times the groups' own spread: a gap in one sheet under
// Gaussian noise is about its spread at the tails, while the faces of a
// slab four spacings thick under noise of 0.3 spacings leave a gap of about
// six times theirs (test_edge_sides.cpp).
constexpr double kSheetGap = 3.0;

// The standard deviation of the heights [first, cut) and [cut, last) about
// their own means, pooled.
double pooled_spread(const std::vector<double>& heights, std::size_t first, std::size_t cut,
                     std::size_t last) {
  double squares = 0;
  for (auto [from, to] : {std::pair{first, cut}, std::pair{cut, last}}) {
    double mean = 0;
    for (std::size_t k = from; k < to; ++k) mean += heights[k];
    mean /= double(to - from);
    for (std::size_t k = from; k < to; ++k) squares += (heights[k] - mean) * (heights[k] - mean);
  }
  return std::sqrt(squares / double(last - first));
}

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

std::vector<Index> same_sheet(const std::vector<Point>& samples, std::vector<Index> side,
                              const Point& normal) {
  if (side.size() < 2) return side;
  // Per thread, not per call: this runs for every sample in every round.
  thread_local std::vector<double> heights, sorted;
  const Point& own = samples[side[0]];
  heights.clear();
  for (Index j : side) heights.push_back((samples[j] - own).dot(normal));
  sorted = heights;
  std::sort(sorted.begin(), sorted.end());
  std::size_t first = 0, last = sorted.size();
  while (last - first >= 2) {
    std::size_t cut = first + 1;
    for (std::size_t k = first + 2; k < last; ++k)
      if (sorted[k] - sorted[k - 1] > sorted[cut] - sorted[cut - 1]) cut = k;
    if (sorted[cut] - sorted[cut - 1] <= kSheetGap * pooled_spread(sorted, first, cut, last)) break;
    if (sorted[cut] <= 0) first = cut;
    else last = cut;
  }
  if (first == 0 && last == sorted.size()) return side;
  const double low = sorted[first], high = sorted[last - 1];
  std::size_t kept = 0;
  for (std::size_t k = 0; k < side.size(); ++k)
    if (heights[k] >= low && heights[k] <= high) side[kept++] = side[k];
  side.resize(kept);
  return side;
}

std::vector<Index> same_facing(std::vector<Index> side, const std::vector<Point>& oriented) {
  if (side.empty() || oriented[side[0]].isZero()) return side;
  const Point own = oriented[side[0]];
  side.erase(std::remove_if(side.begin(), side.end(),
                            [&](Index j) { return own.dot(oriented[j]) < 0; }),
             side.end());
  return side;
}

}  // namespace powercrust::internal
