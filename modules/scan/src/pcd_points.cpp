// SPDX-License-Identifier: GPL-3.0-or-later
// The PCD reader (kept alone: PCL's io headers are slow to compile).
#include <cmath>
#include <filesystem>

#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "powercrust/error.h"
#include "powercrust/scan/scan.h"

namespace powercrust::scan {
namespace {

bool has_xyz(const pcl::PCLPointCloud2& blob) {
  const auto has = [&](const char* name) {
    for (const auto& f : blob.fields)
      if (f.name == name) return true;
    return false;
  };
  return has("x") && has("y") && has("z");
}

}  // namespace

std::vector<Point> read_pcd_points(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw powercrust::Error(path + ": no such file");
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  // PCL throws on some malformed headers and returns < 0 on others; and it
  // maps a binary body without checking the file holds it (a truncated file
  // would crash it), so that is checked here first.
  int status = -1;
  try {
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, type = 0;
    unsigned int data_start = 0;
    status = reader.readHeader(path, blob, origin, orientation, version, type, data_start);
    // PCL's read() crashes on some headers readHeader() accepts (no fields).
    if (status >= 0 && !has_xyz(blob)) throw powercrust::Error(path + ": PCD file has no x y z fields");
    if (status >= 0 && blob.width * blob.height == 0) throw powercrust::Error(path + ": no points");
    const auto body = std::uintmax_t(blob.width) * blob.height * blob.point_step;
    if (status >= 0 && type == 1 && std::filesystem::file_size(path) < data_start + body)
      throw powercrust::Error(path + ": PCD file is truncated");
    if (status >= 0) status = reader.read(path, blob);
  } catch (const powercrust::Error&) {
    throw;
  } catch (const std::exception&) {
    status = -1;
  }
  if (status < 0) throw powercrust::Error(path + ": not a readable PCD file");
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
