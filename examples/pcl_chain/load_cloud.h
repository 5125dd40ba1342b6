// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace pcl_chain {

struct LoadedCloud {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;  // dense: finite points only
  std::string reader;                         // which reader succeeded, for the log
  std::size_t dropped_nonfinite = 0;          // NaN points left out
};

// .pcd: pcl::io::loadPCDFile. .ply: pcl::io::loadPLYFile, and when PCL
// cannot read the file (Stanford range scans: their range_grid element) or
// cannot give float x y z (double coordinates), powercrust's own PLY reader.
// .xyz/.txt/.pts: powercrust's reader. PCL reads a range_grid as an
// organized cloud with NaN where a pixel saw nothing; those are dropped, so
// that the outlier filter gets an unorganized cloud of real points.
// Throws powercrust::Error.
LoadedCloud load_cloud(const std::string& path);

}  // namespace pcl_chain
