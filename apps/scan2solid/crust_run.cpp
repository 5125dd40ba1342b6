// SPDX-License-Identifier: GPL-3.0-or-later
#include "crust_run.h"

#include <new>

#include "pcl/surface/power_crust.h"
#include "powercrust/error.h"
#include "powercrust/scan/scan_chain.h"

namespace scan2solid::app {

powercrust::Result reconstruct_merged(const std::vector<powercrust::Point>& merged,
                                      const powercrust::Options& options,
                                      const powercrust::ProgressCallback& progress) {
  pcl::PowerCrust<pcl::PointNormal> crust;
  crust.setInputCloud(powercrust::scan::point_normal_cloud(merged));
  crust.setOptions(options);
  crust.setProgressCallback(progress);
  pcl::PolygonMesh unused;
  crust.reconstruct(unused);  // the result (crust, medial axis) is kept in the object
  if (const powercrust::Result* result = crust.getResult()) return *result;
  // pcl::PowerCrust reports failures as text; give them back their kind.
  const std::string& error = crust.getLastError();
  if (error == "cancelled") throw powercrust::Cancelled();
  if (error == std::bad_alloc().what()) throw std::bad_alloc();
  throw powercrust::Error(error);
}

}  // namespace scan2solid::app
