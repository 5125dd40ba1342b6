// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// One scan's samples in its own frame, with a k-d tree and a unit normal per
// sample. Built once per scan: queries from other scans are moved into this
// frame (a rigid motion keeps distances), so no tree is ever rebuilt when
// poses change. PCL stays inside the .cpp.
class ScanSurface {
 public:
  static constexpr int kNormalNeighbours = 16;
  // normal_neighbours: samples used to fit each tangent plane (PCA) where
  // `normals` (empty, or one per point) gives none: a zero vector there.
  explicit ScanSurface(const std::vector<Point>& points, int normal_neighbours = kNormalNeighbours,
                       const std::vector<Eigen::Vector3d>& normals = {});
  ~ScanSurface();
  ScanSurface(ScanSurface&&) noexcept;
  ScanSurface& operator=(ScanSurface&&) noexcept;

  std::size_t size() const { return points_.size(); }
  const Point& point(std::size_t i) const { return points_[i]; }
  // Unoriented (sign arbitrary): only used as a plane, |n . d|.
  const Eigen::Vector3d& normal(std::size_t i) const { return normals_[i]; }
  // How many normals were fitted here (PCA) rather than given.
  std::size_t fitted_normals() const { return fitted_normals_; }

  // The sample nearest to q (scan frame) if one is closer than
  // max_distance; found = false otherwise. Far queries (the scan's other
  // side) are rejected quickly by the bounding box and the radius bound.
  struct Nearest {
    bool found = false;
    std::size_t index = 0;
    double squared_distance = 0;
  };
  Nearest nearest(const Point& q, double max_distance) const;
  // Distance from sample i to its nearest other sample.
  double spacing_at(std::size_t i) const;

 private:
  struct Tree;
  std::vector<Point> points_;
  std::vector<Eigen::Vector3d> normals_;
  std::size_t fitted_normals_ = 0;
  Eigen::AlignedBox3d box_;
  std::unique_ptr<Tree> tree_;
};

// The median, over an even subset of every scan's samples, of the distance
// to the nearest other sample of the same scan: the scans' sample spacing.
double median_sample_spacing(const std::vector<ScanSurface>& surfaces, std::size_t per_scan = 2000);

}  // namespace powercrust::scan
