// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/pcl/result_conversion.h"

#include <pcl/conversions.h>

namespace powercrust::pcl_io {

// The header stays (PCL copies the input's before reconstructing); the
// fields go too, so that an empty mesh does not claim the input's layout.
void clear(pcl::PolygonMesh& mesh) {
  const pcl::PCLHeader header = mesh.cloud.header;
  mesh.cloud = pcl::PCLPointCloud2();
  mesh.cloud.header = header;
  mesh.polygons.clear();
}

void crust_to_polygon_mesh(const Result& r, pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  cloud.reserve(r.crust.vertices.size());
  for (const Point& p : r.crust.vertices)
    cloud.push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::toPCLPointCloud2(cloud, mesh.cloud);
  mesh.polygons.resize(r.crust.faces.size());
  for (std::size_t f = 0; f < r.crust.faces.size(); ++f)
    mesh.polygons[f].vertices.assign(r.crust.faces.begin(f), r.crust.faces.end(f));
}

void medial_axis_to_polygon_mesh(const Result& r, pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZI> cloud;
  for (Index p : r.power_shape.vertex_pole) {
    const Pole& pole = r.poles[p];
    pcl::PointXYZI q(float(pole.radius));
    q.x = float(pole.center.x()), q.y = float(pole.center.y()), q.z = float(pole.center.z());
    cloud.push_back(q);
  }
  pcl::toPCLPointCloud2(cloud, mesh.cloud);
  mesh.polygons.resize(r.power_shape.triangles.size());
  for (std::size_t t = 0; t < r.power_shape.triangles.size(); ++t) {
    const auto& tri = r.power_shape.triangles[t];
    mesh.polygons[t].vertices.assign(tri.begin(), tri.end());
  }
}

void poles_to_cloud(const Result& r, pcl::PointCloud<pcl::PointXYZI>& cloud,
                    std::vector<PoleLabel>* labels) {
  cloud.clear();
  if (labels) labels->clear();
  for (const Pole& pole : r.poles) {
    pcl::PointXYZI q(float(pole.radius));
    q.x = float(pole.center.x()), q.y = float(pole.center.y()), q.z = float(pole.center.z());
    cloud.push_back(q);
    if (labels) labels->push_back(pole.label);
  }
}

}  // namespace powercrust::pcl_io
