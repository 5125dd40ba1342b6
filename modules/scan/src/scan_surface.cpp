// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/scan_surface.h"

#include <algorithm>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>
#include <flann/util/result_set.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "powercrust/error.h"

namespace powercrust::scan {

// FLANN's k-d tree, the one pcl::KdTreeFLANN builds (15 points a leaf, in
// float), queried one point at a time through findNeighbors. PCL's
// single-point queries go through FLANN's batch search, which opens an
// OpenMP parallel region per query: on the Buddha's registration that was
// 12.8M futex calls and a third of the run. Same tree, same search: the
// same neighbours.
struct ScanSurface::Tree {
  using Index = flann::KDTreeSingleIndex<flann::L2_Simple<float>>;
  std::vector<float> coordinates;  // x y z a sample: the data the index reads
  std::unique_ptr<Index> index;
  flann::SearchParams params{-1, 0.0f, true};
};

namespace {

// The one nearest sample strictly closer than a squared radius: FLANN's
// KNNRadiusResultSet with capacity 1, without its heap and allocation.
class NearestWithin final : public flann::ResultSet<float> {
 public:
  explicit NearestWithin(float squared_radius) : worst_(squared_radius) {}
  bool full() const override { return true; }
  void addPoint(float squared_distance, std::size_t index) override {
    if (squared_distance >= worst_) return;
    worst_ = squared_distance;
    index_ = index;
    found_ = true;
  }
  float worstDist() const override { return worst_; }
  bool found() const { return found_; }
  std::size_t index() const { return index_; }

 private:
  float worst_;
  std::size_t index_ = 0;
  bool found_ = false;
};

pcl::PointCloud<pcl::PointXYZ>::Ptr float_cloud(const std::vector<Point>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Point& p : points)
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return cloud;
}

// PCA normals (pcl::NormalEstimation over k neighbours) of the listed
// samples, written into `normals`. It takes a tree of PCL's own: built
// only for scans that came without normals (point files; range grids and
// .ply normals need none).
void estimate_normals(const std::vector<Point>& points, int neighbours,
                      const pcl::IndicesPtr& wanted, std::vector<Eigen::Vector3d>& normals) {
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(float_cloud(points));
  estimation.setIndices(wanted);
  using Tree = pcl::search::KdTree<pcl::PointXYZ>;
  estimation.setSearchMethod(Tree::Ptr(new Tree));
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
  tree_->coordinates.reserve(3 * points_.size());
  for (const Point& p : points_)
    for (int k = 0; k < 3; ++k) tree_->coordinates.push_back(float(p[k]));
  tree_->index = std::make_unique<Tree::Index>(
      flann::Matrix<float>(tree_->coordinates.data(), points_.size(), 3),
      flann::KDTreeSingleIndexParams(15));
  tree_->index->buildIndex();
  for (const Point& p : points_) box_.extend(p);
  if (!normals.empty() && normals.size() != points_.size())
    throw powercrust::Error("a scan's normals must be one per point");
  normals_.assign(points_.size(), Eigen::Vector3d::UnitZ());
  const pcl::IndicesPtr missing = take_given_normals(normals, normals_);
  fitted_normals_ = missing->size();
  if (!missing->empty())
    estimate_normals(points_, normal_neighbours, missing, normals_);
}

ScanSurface::~ScanSurface() = default;
ScanSurface::ScanSurface(ScanSurface&&) noexcept = default;
ScanSurface& ScanSurface::operator=(ScanSurface&&) noexcept = default;

ScanSurface::Nearest ScanSurface::nearest(const Point& q, double max_distance) const {
  if (box_.exteriorDistance(q) >= max_distance) return {};
  const float query[3] = {float(q.x()), float(q.y()), float(q.z())};
  // A search bounded by max_distance: much faster than an unbounded one for
  // far queries.
  NearestWithin nearest(static_cast<float>(max_distance * max_distance));
  tree_->index->findNeighbors(nearest, query, tree_->params);
  if (!nearest.found()) return {};
  // The float tree finds the sample; the distance is recomputed in double.
  const std::size_t i = nearest.index();
  return {true, i, (points_[i] - q).squaredNorm()};
}

double ScanSurface::spacing_at(std::size_t i) const {
  flann::KNNSimpleResultSet<float> two(2);
  tree_->index->findNeighbors(two, &tree_->coordinates[3 * i], tree_->params);
  std::size_t index[2] = {i, i};
  float squared[2];
  two.copy(index, squared, 2, true);
  return (points_[index[1]] - points_[i]).norm();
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
