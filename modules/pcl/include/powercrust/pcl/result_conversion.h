// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Power crust results as PCL data: the crust and the medial axis as
// pcl::PolygonMesh (polygons kept), the poles as a point cloud.
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "powercrust/result.h"

namespace powercrust::pcl_io {

// The crust: cloud = crust vertices (x y z), polygons = crust faces.
void crust_to_polygon_mesh(const Result& result, pcl::PolygonMesh& mesh);

// The power shape: cloud = inner pole centres with the ball radius in
// "intensity" (PointXYZI), polygons = its triangles. Edges in no triangle
// are not representable in a PolygonMesh and are left out here.
void medial_axis_to_polygon_mesh(const Result& result, pcl::PolygonMesh& mesh);

// Every pole: x y z = centre, intensity = polar ball radius; its label, in
// the same order, in *labels when given.
void poles_to_cloud(const Result& result, pcl::PointCloud<pcl::PointXYZI>& centres_and_radii,
                    std::vector<PoleLabel>* labels = nullptr);

void clear(pcl::PolygonMesh& mesh);

}  // namespace powercrust::pcl_io
