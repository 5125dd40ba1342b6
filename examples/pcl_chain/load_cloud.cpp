// SPDX-License-Identifier: GPL-3.0-or-later
#include "load_cloud.h"

#include <algorithm>
#include <cctype>

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/common/point_tests.h>
#include <pcl/io/ply_io.h>

#include "powercrust/error.h"
#include "powercrust/mesh/point_io.h"

namespace pcl_chain {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

std::string extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

// PCL converts a field only when its type matches the point's: x y z must
// be float, or fromPCLPointCloud2 leaves them zero (with a warning).
bool has_float_xyz(const pcl::PCLPointCloud2& blob) {
  int found = 0;
  for (const auto& f : blob.fields)
    if ((f.name == "x" || f.name == "y" || f.name == "z") &&
        f.datatype == pcl::PCLPointField::FLOAT32)
      ++found;
  return found == 3;
}

// PCL's readers print their complaints; this program reports a failure in
// one line of its own, and a PLY file PCL cannot read goes to the fallback.
class QuietPcl {
 public:
  QuietPcl() : level_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  }
  ~QuietPcl() { pcl::console::setVerbosityLevel(level_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL level_;
};

bool load_ply_with_pcl(const std::string& path, Cloud& cloud) {
  pcl::PCLPointCloud2 blob;
  {
    const QuietPcl quiet;
    if (pcl::io::loadPLYFile(path, blob) < 0 || !has_float_xyz(blob)) return false;
  }
  pcl::fromPCLPointCloud2(blob, cloud);
  return true;
}

// The samples of a point file as a dense cloud (NaN points dropped).
LoadedCloud load_with_powercrust(const std::string& path) {
  powercrust::mesh::ReadOptions options;
  options.skip_nonfinite = true;
  const auto data = powercrust::mesh::read_point_file(path, options);
  Cloud::Ptr cloud(new Cloud);
  cloud->reserve(data.points.size());
  for (const auto& p : data.points)
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  return {cloud, "powercrust::mesh::read_point_file", data.skipped_nonfinite};
}

// What PCL read, as a dense unorganized cloud. Every point is looked at:
// PCL's PLY reader marks the NaN-padded grid of a range scan dense.
LoadedCloud finite_points(const Cloud& cloud, const std::string& reader) {
  LoadedCloud loaded{Cloud::Ptr(new Cloud), reader, 0};
  loaded.cloud->reserve(cloud.size());
  for (const pcl::PointXYZ& p : cloud) {
    if (pcl::isFinite(p)) loaded.cloud->push_back(p);
  }
  loaded.dropped_nonfinite = cloud.size() - loaded.cloud->size();
  return loaded;
}

}  // namespace

LoadedCloud load_cloud(const std::string& path) {
  const std::string ext = extension(path);
  Cloud::Ptr cloud(new Cloud);
  if (ext == ".pcd") {
    const QuietPcl quiet;
    if (pcl::io::loadPCDFile(path, *cloud) < 0)
      throw powercrust::Error("cannot read " + path + " with pcl::io::loadPCDFile");
    return finite_points(*cloud, "pcl::io::loadPCDFile");
  }
  if (ext == ".ply" && load_ply_with_pcl(path, *cloud))
    return finite_points(*cloud, "pcl::io::loadPLYFile");
  return load_with_powercrust(path);
}

}  // namespace pcl_chain
