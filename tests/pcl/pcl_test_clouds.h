// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the pcl::PowerCrust tests: PCL clouds of test-shape samples, and
// the topology of what came out.
#include <cstddef>
#include <string>
#include <vector>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>

#include "powercrust/result.h"
#include "powercrust/surface_check.h"

namespace powercrust::pcl_test {

// n points uniformly on the unit sphere around the origin (seed fixed).
std::vector<Point> sphere_points(std::size_t n, unsigned seed = 3);

// Any PCL point type: only x y z are set, every other field stays default.
template <class PointT>
pcl::PointCloud<PointT> make_cloud(const std::vector<Point>& points) {
  pcl::PointCloud<PointT> cloud;
  cloud.reserve(points.size());
  for (const Point& p : points) {
    PointT q;
    q.x = float(p.x()), q.y = float(p.y()), q.z = float(p.z());
    cloud.push_back(q);
  }
  return cloud;
}

template <class PointT>
typename pcl::PointCloud<PointT>::Ptr make_cloud_ptr(const std::vector<Point>& points) {
  return typename pcl::PointCloud<PointT>::Ptr(new pcl::PointCloud<PointT>(make_cloud<PointT>(points)));
}

// check_surface on the mesh's polygons, over the mesh cloud's points.
SurfaceTopology topology(const pcl::PolygonMesh& mesh);

// Polygons with more than three corners.
std::size_t polygons_above_triangles(const pcl::PolygonMesh& mesh);

// The mesh cloud's x y z, in order.
std::vector<Point> mesh_points(const pcl::PolygonMesh& mesh);

}  // namespace powercrust::pcl_test
