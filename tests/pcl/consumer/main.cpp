// SPDX-License-Identifier: GPL-3.0-or-later
// Uses the installed pcl::PowerCrust as a user would. Exit status 0 only if
// both reconstructions are closed surfaces made of polygons (not triangles).
#include <cmath>
#include <cstdio>
#include <random>

#include <pcl/surface/power_crust.h>

#include "powercrust/mesh/surface_report.h"
#include "powercrust/surface_check.h"

namespace {

pcl::PointCloud<pcl::PointXYZ>::Ptr sphere_cloud(int n) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  std::mt19937 rng(1);
  std::normal_distribution<float> g;
  while (int(cloud->size()) < n) {
    const float x = g(rng), y = g(rng), z = g(rng), r = std::sqrt(x * x + y * y + z * z);
    if (r > 1e-3f) cloud->push_back(pcl::PointXYZ(x / r, y / r, z / r));
  }
  return cloud;
}

bool check(const char* what, const powercrust::SurfaceTopology& t, std::size_t polygons) {
  const bool ok = t.closed_oriented_manifold() && polygons > 0;
  std::printf("%s: %zu faces, %zu with more than 3 corners, %s\n", what, t.faces, polygons,
              ok ? "closed" : "NOT closed or only triangles");
  return ok;
}

bool check_polygon_mesh(const pcl::PolygonMesh& mesh) {
  powercrust::Polygons faces;
  std::size_t polygons = 0;
  for (const pcl::Vertices& v : mesh.polygons) {
    const std::vector<std::uint32_t> corners(v.vertices.begin(), v.vertices.end());
    faces.add(corners.data(), corners.data() + corners.size());
    polygons += corners.size() > 3;
  }
  const std::size_t points = std::size_t(mesh.cloud.width) * mesh.cloud.height;
  return check("pcl::PolygonMesh", powercrust::check_surface(faces, points), polygons);
}

bool check_poly_mesh(const powercrust::mesh::PolyMesh& mesh) {
  std::size_t polygons = 0;
  for (const auto f : mesh.faces()) polygons += mesh.valence(f) > 3;
  return check("OpenMesh PolyMesh", powercrust::mesh::check_mesh(mesh), polygons);
}

}  // namespace

int main() {
  pcl::PowerCrust<pcl::PointXYZ> power_crust;
  power_crust.setInputCloud(sphere_cloud(800));

  pcl::PolygonMesh mesh;
  power_crust.reconstruct(mesh);
  powercrust::mesh::PolyMesh poly;
  const bool ok = power_crust.reconstruct(poly);

  const bool a = check_polygon_mesh(mesh), b = ok && check_poly_mesh(poly);
  return a && b ? 0 : 1;
}
