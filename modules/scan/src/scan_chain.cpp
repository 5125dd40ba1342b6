// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/scan_chain.h"

#include <cmath>
#include <cstdint>

#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include "powercrust/error.h"
#include "powercrust/scan/range_grid_normals.h"

namespace powercrust::scan {

pcl::PointCloud<pcl::PointNormal>::Ptr point_normal_cloud(const std::vector<Point>& points,
                                                          const std::vector<Point>& known) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr xyz(new pcl::PointCloud<pcl::PointXYZ>);
  Point centroid = Point::Zero();
  for (const Point& p : points)
    xyz->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z()))), centroid += p;
  if (!points.empty()) centroid /= double(points.size());
  pcl::PointCloud<pcl::Normal> normals;
  if (points.size() > 3) {
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
    estimation.setInputCloud(xyz);
    estimation.setSearchMethod(
        pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    estimation.setKSearch(16);
    estimation.compute(normals);
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr out(new pcl::PointCloud<pcl::PointNormal>);
  out->reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = (*xyz)[i].getVector3fMap();
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    if (i < normals.size()) n = normals[i].getNormalVector3fMap();
    if (!n.allFinite()) n.setZero();
    if (n.dot((points[i] - centroid).cast<float>()) < 0) n = -n;
    if (i < known.size() && !known[i].isZero()) n = known[i].cast<float>();
    p.getNormalVector3fMap() = n;
    p.curvature = 0;
    out->push_back(p);
  }
  return out;
}

ScanPoints scan_points_of(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  ScanPoints out;
  RangeGrid grid{int(cloud.width), int(cloud.height), {}};
  for (const auto& p : cloud) {
    const bool seen = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
    grid.cells.push_back(seen ? std::int32_t(out.points.size()) : -1);
    if (seen) out.points.emplace_back(p.x, p.y, p.z);
  }
  if (cloud.isOrganized() && grid.cells.size() == std::size_t(grid.width) * std::size_t(grid.height))
    out.normals = range_grid_normals(out.points, grid, 2, ScannerAt::Origin);
  return out;
}

ChainResult align_and_merge(const std::vector<CloudScan>& clouds, const PipelineOptions& options,
                            const StageProgress& progress) {
  if (clouds.empty()) throw powercrust::Error("no scans");
  std::vector<Scan> scans;
  for (const CloudScan& c : clouds) {
    if (!c.cloud) throw powercrust::Error(c.name + ": no cloud");
    Scan scan;
    scan.name = c.name;
    ScanPoints read = scan_points_of(*c.cloud);
    scan.points = std::move(read.points);
    scan.normals = std::move(read.normals);
    if (scan.points.empty()) throw powercrust::Error(c.name + ": no points");
    scan.initial_pose = scan.pose = c.pose;
    scans.push_back(std::move(scan));
  }
  PipelineResult result = process_scans(std::move(scans), options, progress);
  ChainResult out;
  out.merged = point_normal_cloud(result.points, result.normals);
  for (const Scan& s : result.scans) out.poses.push_back(s.pose);
  out.report = std::move(result.report);
  return out;
}

}  // namespace powercrust::scan
