// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/scan_merge.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "powercrust/error.h"
#include "powercrust/scan/scan_surface.h"

namespace powercrust::scan {
namespace {

struct Cell {
  Point sum = Point::Zero();
  Point normal_sum = Point::Zero();
  std::size_t count = 0, normals = 0;
  std::size_t first = 0;  // input order of the cell's first point
};

// 21 bits per axis: a million cells each way, far beyond any scan.
std::uint64_t cell_key(const Point& p, const Point& origin, double leaf) {
  const Eigen::Vector3d c = ((p - origin) / leaf).array().floor();
  const auto axis = [](double v) { return std::uint64_t(std::int64_t(v)) & 0x1fffff; };
  return axis(c.x()) | axis(c.y()) << 21 | axis(c.z()) << 42;
}

}  // namespace

OrientedPoints voxel_merge(const std::vector<Point>& points, const std::vector<Point>& normals,
                           double leaf) {
  if (!(leaf > 0) || !std::isfinite(leaf)) throw powercrust::Error("voxel leaf must be positive");
  if (points.empty()) return {};
  Point origin = points.front(), top = points.front();
  for (const Point& p : points) origin = origin.cwiseMin(p), top = top.cwiseMax(p);
  if (((top - origin) / leaf).maxCoeff() >= double(1 << 21))
    throw powercrust::Error("voxel leaf too small for the points' extent");
  std::unordered_map<std::uint64_t, Cell> cells;
  cells.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    Cell& cell = cells[cell_key(points[i], origin, leaf)];
    if (cell.count++ == 0) cell.first = i;
    cell.sum += points[i];
    if (i < normals.size() && !normals[i].isZero()) cell.normal_sum += normals[i], ++cell.normals;
  }
  // Output in input order of the cells' first points: deterministic, and
  // neighbouring cells stay close in memory for the crust's spatial sort.
  std::vector<const Cell*> order;
  order.reserve(cells.size());
  for (const auto& entry : cells) order.push_back(&entry.second);
  std::sort(order.begin(), order.end(),
            [](const Cell* a, const Cell* b) { return a->first < b->first; });
  OrientedPoints out;
  out.points.reserve(order.size());
  for (const Cell* cell : order) out.points.push_back(cell->sum / double(cell->count));
  if (normals.empty()) return out;
  out.normals.reserve(order.size());
  for (const Cell* cell : order) {
    const double length = cell->normal_sum.norm();
    const bool agree = cell->normals > 0 && length >= 0.5 * double(cell->normals);
    out.normals.push_back(agree ? Point(cell->normal_sum / length) : Point::Zero());
  }
  return out;
}

std::vector<Point> voxel_merge(const std::vector<Point>& points, double leaf) {
  return voxel_merge(points, {}, leaf).points;
}

double median_spacing(const std::vector<Point>& points, std::size_t samples) {
  if (points.size() < 3) return points.size() == 2 ? (points[0] - points[1]).norm() : 0;
  std::vector<ScanSurface> one;
  one.emplace_back(points, 3);
  return median_sample_spacing(one, samples);
}

}  // namespace powercrust::scan
