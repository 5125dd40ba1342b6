// SPDX-License-Identifier: GPL-3.0-or-later
// The PCD reader (kept alone: PCL's io headers are slow to compile).
#include <cmath>
#include <filesystem>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "powercrust/error.h"
#include "powercrust/scan/scan.h"

namespace powercrust::scan {

std::vector<Point> read_pcd_points(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw powercrust::Error(path + ": no such file");
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  // PCL throws on some malformed headers and returns < 0 on others.
  int status = -1;
  try {
    status = reader.read(path, blob);
  } catch (const std::exception&) {
    status = -1;
  }
  if (status < 0) throw powercrust::Error(path + ": not a readable PCD file");
  const auto has = [&](const char* name) {
    for (const auto& f : blob.fields)
      if (f.name == name) return true;
    return false;
  };
  if (!has("x") || !has("y") || !has("z")) throw powercrust::Error(path + ": PCD file has no x y z fields");
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(blob, cloud);
  std::vector<Point> points;
  points.reserve(cloud.size());
  for (const auto& p : cloud)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      points.emplace_back(p.x, p.y, p.z);
  if (points.empty()) throw powercrust::Error(path + ": no points");
  return points;
}

}  // namespace powercrust::scan
