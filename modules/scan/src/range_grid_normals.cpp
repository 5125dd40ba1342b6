// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/range_grid_normals.h"

#include <algorithm>

#include <Eigen/Eigenvalues>

#include "powercrust/error.h"

namespace powercrust::scan {
namespace {

std::int32_t cell(const RangeGrid& g, int r, int c) {
  return g.cells[std::size_t(r) * std::size_t(g.width) + std::size_t(c)];
}

// The median distance between the samples of horizontally and vertically
// adjacent pixels: the scan's pixel spacing, over the whole grid.
double pixel_spacing(const std::vector<Point>& points, const RangeGrid& g) {
  std::vector<double> d;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) {
      const std::int32_t i = cell(g, r, c);
      if (i < 0) continue;
      const std::int32_t right = c + 1 < g.width ? cell(g, r, c + 1) : -1;
      const std::int32_t below = r + 1 < g.height ? cell(g, r + 1, c) : -1;
      for (std::int32_t j : {right, below})
        if (j >= 0) d.push_back((points[std::size_t(i)] - points[std::size_t(j)]).norm());
    }
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + long(d.size() / 2), d.end());
  return d[d.size() / 2];
}

void check_grid(const std::vector<Point>& points, const RangeGrid& g) {
  if (g.width < 1 || g.height < 1 ||
      g.cells.size() != std::size_t(g.width) * std::size_t(g.height))
    throw powercrust::Error("range grid of " + std::to_string(g.cells.size()) +
                            " cells is not " + std::to_string(g.width) + " x " +
                            std::to_string(g.height));
  for (std::int32_t i : g.cells)
    if (i >= 0 && std::size_t(i) >= points.size())
      throw powercrust::Error("range grid names point " + std::to_string(i) + " of " +
                              std::to_string(points.size()));
}

// The plane normal of the samples around pixel (r, c) within `reach` of
// point p; zero with fewer than 4 samples.
Eigen::Vector3d fit_at(const std::vector<Point>& points, const RangeGrid& g, int r, int c,
                       int radius, const Point& p, double reach) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  int n = 0;
  for (int rr = std::max(0, r - radius); rr <= std::min(g.height - 1, r + radius); ++rr)
    for (int cc = std::max(0, c - radius); cc <= std::min(g.width - 1, c + radius); ++cc) {
      const std::int32_t j = cell(g, rr, cc);
      if (j < 0) continue;
      const Eigen::Vector3d q = points[std::size_t(j)] - p;  // about p: no cancellation
      if (q.squaredNorm() > reach * reach) continue;
      sum += q;
      outer += q * q.transpose();
      ++n;
    }
  if (n < 4) return Eigen::Vector3d::Zero();
  const Eigen::Vector3d mean = sum / n;
  const Eigen::Matrix3d covariance = outer / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  if (eigen.info() != Eigen::Success) return Eigen::Vector3d::Zero();
  // A line of samples (a one-pixel-wide strip) has no plane.
  if (eigen.eigenvalues()(1) <= 1e-12 * eigen.eigenvalues()(2)) return Eigen::Vector3d::Zero();
  return eigen.eigenvectors().col(0);  // smallest eigenvalue first
}

void face_the_scanner(const std::vector<Point>& points, ScannerAt scanner,
                      std::vector<Eigen::Vector3d>& normals) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d towards =
        scanner == ScannerAt::FarAlongPlusZ ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d(-points[i]);
    if (normals[i].dot(towards) < 0) normals[i] = -normals[i];
  }
}

}  // namespace

std::vector<Eigen::Vector3d> range_grid_normals(const std::vector<Point>& points,
                                                const RangeGrid& grid, int radius,
                                                ScannerAt scanner) {
  check_grid(points, grid);
  std::vector<Eigen::Vector3d> normals(points.size(), Eigen::Vector3d::Zero());
  const double reach = 4 * pixel_spacing(points, grid);
  if (!(reach > 0)) return normals;
  for (int r = 0; r < grid.height; ++r)
    for (int c = 0; c < grid.width; ++c) {
      const std::int32_t i = cell(grid, r, c);
      if (i >= 0)
        normals[std::size_t(i)] = fit_at(points, grid, r, c, radius, points[std::size_t(i)], reach);
    }
  face_the_scanner(points, scanner, normals);
  return normals;
}

}  // namespace powercrust::scan
