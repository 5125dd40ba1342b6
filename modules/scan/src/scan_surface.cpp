// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/scan_surface.h"

#include <algorithm>

#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "powercrust/error.h"

namespace powercrust::scan {

struct ScanSurface::Tree {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::search::KdTree<pcl::PointXYZ>::Ptr search{new pcl::search::KdTree<pcl::PointXYZ>};
};

namespace {

// PCA normals (pcl::NormalEstimation over k neighbours) of the listed
// samples, written into `normals`.
void estimate_normals(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud,
                      const pcl::search::KdTree<pcl::PointXYZ>::Ptr& search, int neighbours,
                      const pcl::IndicesPtr& wanted, std::vector<Eigen::Vector3d>& normals) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(cloud);
  estimation.setIndices(wanted);
  estimation.setSearchMethod(search);
  estimation.setKSearch(neighbours);
  pcl::PointCloud<pcl::Normal> fitted;  // one per wanted index, in order
  estimation.compute(fitted);
  for (std::size_t k = 0; k < fitted.size(); ++k) {
    const Eigen::Vector3d n = fitted[k].getNormalVector3fMap().cast<double>();
    // Too few neighbours: any direction, which the normal test then rejects.
    normals[std::size_t((*wanted)[k])] =
        n.allFinite() && n.norm() > 0.5 ? n.normalized() : Eigen::Vector3d::UnitZ();
  }
}

// The given normals where they are usable; the samples without one.
pcl::IndicesPtr take_given_normals(const std::vector<Eigen::Vector3d>& given,
                                   std::vector<Eigen::Vector3d>& normals) {
  pcl::IndicesPtr missing(new pcl::Indices);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const bool usable = i < given.size() && given[i].allFinite() && given[i].norm() > 0.5;
    if (usable) normals[i] = given[i].normalized();
    else missing->push_back(static_cast<pcl::index_t>(i));
  }
  return missing;
}

}  // namespace

ScanSurface::ScanSurface(const std::vector<Point>& points, int normal_neighbours,
                         const std::vector<Eigen::Vector3d>& normals)
    : points_(points), tree_(std::make_unique<Tree>()) {
  if (points_.size() < 3) throw powercrust::Error("a scan needs at least 3 points");
  tree_->cloud->reserve(points_.size());
  for (const Point& p : points_)
    tree_->cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  tree_->search->setInputCloud(tree_->cloud);
  for (const Point& p : points_) box_.extend(p);
  if (!normals.empty() && normals.size() != points_.size())
    throw powercrust::Error("a scan's normals must be one per point");
  normals_.assign(points_.size(), Eigen::Vector3d::UnitZ());
  const pcl::IndicesPtr missing = take_given_normals(normals, normals_);
  fitted_normals_ = missing->size();
  if (!missing->empty())
    estimate_normals(tree_->cloud, tree_->search, normal_neighbours, missing, normals_);
}

ScanSurface::~ScanSurface() = default;
ScanSurface::ScanSurface(ScanSurface&&) noexcept = default;
ScanSurface& ScanSurface::operator=(ScanSurface&&) noexcept = default;

ScanSurface::Nearest ScanSurface::nearest(const Point& q, double max_distance) const {
  if (box_.exteriorDistance(q) >= max_distance) return {};
  const pcl::PointXYZ query(float(q.x()), float(q.y()), float(q.z()));
  thread_local pcl::Indices index;
  thread_local std::vector<float> squared;
  // A radius search with one result is a nearest search that prunes by
  // max_distance: much faster than an unbounded one for far queries.
  if (tree_->search->radiusSearch(query, max_distance, index, squared, 1) == 0) return {};
  // The float tree finds the sample; the distance is recomputed in double.
  const std::size_t i = static_cast<std::size_t>(index[0]);
  return {true, i, (points_[i] - q).squaredNorm()};
}

double ScanSurface::spacing_at(std::size_t i) const {
  pcl::Indices index(2);
  std::vector<float> squared(2);
  tree_->search->nearestKSearch((*tree_->cloud)[i], 2, index, squared);
  return (points_[static_cast<std::size_t>(index[1])] - points_[i]).norm();
}

double median_sample_spacing(const std::vector<ScanSurface>& surfaces, std::size_t per_scan) {
  std::vector<double> spacing;
  for (const ScanSurface& s : surfaces) {
    const std::size_t step = std::max<std::size_t>(1, s.size() / per_scan);
    for (std::size_t i = 0; i < s.size(); i += step) spacing.push_back(s.spacing_at(i));
  }
  if (spacing.empty()) return 0;
  auto mid = spacing.begin() + spacing.size() / 2;
  std::nth_element(spacing.begin(), mid, spacing.end());
  return *mid;
}

}  // namespace powercrust::scan
