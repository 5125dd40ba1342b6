// SPDX-License-Identifier: GPL-3.0-or-later
// The PCL-based PLY reader (kept alone: PCL's io headers are slow to compile).
#include <cmath>
#include <filesystem>

#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include "powercrust/error.h"
#include "powercrust/scan/scan.h"

namespace powercrust::scan {

std::vector<Point> read_ply_points(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw powercrust::Error(path + ": no such file");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::PLYReader reader;
  if (reader.read(path, cloud) < 0) throw powercrust::Error(path + ": not a readable PLY file");
  // A range_grid makes PCL return an organised cloud with NaN in empty cells.
  std::vector<Point> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      points.emplace_back(p.x, p.y, p.z);
  return points;
}

}  // namespace powercrust::scan
