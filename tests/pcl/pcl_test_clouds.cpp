// SPDX-License-Identifier: GPL-3.0-or-later
#include "pcl_test_clouds.h"

#include <pcl/conversions.h>
#include <pcl/point_types.h>

#include "shapes.h"

namespace powercrust::pcl_test {

std::vector<Point> sphere_points(std::size_t n, unsigned seed) {
  return test::sphere().sample(n, test::Density::Uniform, seed);
}

SurfaceTopology topology(const pcl::PolygonMesh& mesh) {
  Polygons faces;
  for (const pcl::Vertices& polygon : mesh.polygons) {
    const std::vector<std::uint32_t> corners(polygon.vertices.begin(), polygon.vertices.end());
    faces.add(corners.data(), corners.data() + corners.size());
  }
  return check_surface(faces, std::size_t(mesh.cloud.width) * mesh.cloud.height);
}

std::size_t polygons_above_triangles(const pcl::PolygonMesh& mesh) {
  std::size_t n = 0;
  for (const pcl::Vertices& polygon : mesh.polygons) n += polygon.vertices.size() > 3;
  return n;
}

std::vector<Point> mesh_points(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  std::vector<Point> out;
  for (const auto& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace powercrust::pcl_test
