// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/coarse_alignment.h"

#include <cmath>
#include <cstdlib>

#include <Eigen/Eigenvalues>
#include <pcl/features/fpfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_types.h>
#include <pcl/registration/sample_consensus_prerejective.h>
#include <pcl/search/kdtree.h>

#include "powercrust/error.h"

namespace powercrust::scan {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
using Features = pcl::PointCloud<pcl::FPFHSignature33>;

struct ScanFeatures::Data {
  Cloud::Ptr cloud{new Cloud};
  Features::Ptr features{new Features};
};

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr xyz_cloud(const std::vector<Point>& points) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Point& p : points) cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return cloud;
}

// Downsampled points with normals fitted over the full-resolution scan.
Cloud::Ptr downsampled_with_normals(const std::vector<Point>& points, double voxel, double radius) {
  const auto full = xyz_cloud(points);
  pcl::PointCloud<pcl::PointXYZ>::Ptr down(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(full);
  grid.setLeafSize(float(voxel), float(voxel), float(voxel));
  grid.filter(*down);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(down);
  estimation.setSearchSurface(full);
  estimation.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  estimation.setRadiusSearch(radius);
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  std::vector<Point> kept;
  std::vector<Eigen::Vector3d> kept_normals;
  for (std::size_t i = 0; i < down->size(); ++i) {
    const Eigen::Vector3d n = normals[i].getNormalVector3fMap().cast<double>();
    if (!n.allFinite() || n.norm() < 0.5) continue;  // too few neighbours
    kept.push_back((*down)[i].getVector3fMap().cast<double>());
    kept_normals.push_back(n.normalized());
  }
  orient_towards_viewer(kept, kept_normals);
  Cloud::Ptr out(new Cloud);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = kept[i].cast<float>();
    p.getNormalVector3fMap() = kept_normals[i].cast<float>();
    out->push_back(p);
  }
  return out;
}

}  // namespace

void orient_towards_viewer(const std::vector<Point>& points, std::vector<Eigen::Vector3d>& normals) {
  if (points.size() < 3) return;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Point centroid = Point::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
    scatter += normals[i] * normals[i].transpose(), centroid += points[i];
  centroid /= double(points.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  Eigen::Vector3d axis = solver.eigenvectors().col(2);
  // Covariance of height along the axis with squared distance from it:
  // negative when the middle is higher, i.e. the scanner is on +axis.
  double mean_h = 0, mean_r = 0, cov = 0;
  std::vector<double> h(points.size()), r(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d d = points[i] - centroid;
    h[i] = d.dot(axis);
    r[i] = (d - h[i] * axis).squaredNorm();
    mean_h += h[i], mean_r += r[i];
  }
  mean_h /= double(points.size()), mean_r /= double(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) cov += (h[i] - mean_h) * (r[i] - mean_r);
  if (cov > 0) axis = -axis;
  for (Eigen::Vector3d& n : normals)
    if (n.dot(axis) < 0) n = -n;
}

ScanFeatures::ScanFeatures(const std::vector<Point>& points, double voxel, const CoarseOptions& o)
    : data_(std::make_unique<Data>()) {
  if (!(voxel > 0)) throw powercrust::Error("feature voxel must be positive");
  data_->cloud = downsampled_with_normals(points, voxel, o.normal_radius * voxel);
  pcl::FPFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh;
  fpfh.setInputCloud(data_->cloud);
  fpfh.setInputNormals(data_->cloud);
  fpfh.setSearchMethod(pcl::search::KdTree<pcl::PointNormal>::Ptr(new pcl::search::KdTree<pcl::PointNormal>));
  fpfh.setRadiusSearch(o.feature_radius * voxel);
  fpfh.compute(*data_->features);
}

ScanFeatures::~ScanFeatures() = default;
ScanFeatures::ScanFeatures(ScanFeatures&&) noexcept = default;
ScanFeatures& ScanFeatures::operator=(ScanFeatures&&) noexcept = default;
std::size_t ScanFeatures::size() const { return data_->cloud->size(); }

CoarseMatch coarse_align(const ScanFeatures& source, const ScanFeatures& target, double voxel,
                         const CoarseOptions& o) {
  CoarseMatch out;
  if (source.size() < 10 || target.size() < 10) return out;
  pcl::SampleConsensusPrerejective<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> ransac;
  ransac.setInputSource(source.data().cloud);
  ransac.setSourceFeatures(source.data().features);
  ransac.setInputTarget(target.data().cloud);
  ransac.setTargetFeatures(target.data().features);
  ransac.setMaximumIterations(o.iterations);
  ransac.setNumberOfSamples(3);
  ransac.setCorrespondenceRandomness(o.correspondence_randomness);
  ransac.setSimilarityThreshold(float(o.similarity));
  ransac.setMaxCorrespondenceDistance(o.inlier_distance * voxel);
  ransac.setInlierFraction(float(o.min_inlier_fraction));
  std::srand(o.seed);
  Cloud aligned;
  ransac.align(aligned);
  if (!ransac.hasConverged()) return out;
  out.found = true;
  out.source_to_target = Pose(ransac.getFinalTransformation().cast<double>());
  out.inlier_fraction = double(ransac.getInliers().size()) / double(source.size());
  return out;
}

}  // namespace powercrust::scan
