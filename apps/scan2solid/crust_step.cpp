// SPDX-License-Identifier: GPL-3.0-or-later
#include "crust_step.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "pcl/surface/power_crust.h"
#include "powercrust/error.h"

namespace scan2solid::app {

CrustOutput crust_of_merged_scans(const std::vector<powercrust::Point>& merged,
                                  const std::vector<powercrust::Point>& normals,
                                  const powercrust::Options& options,
                                  const powercrust::ProgressCallback& progress) {
  // A PCL cloud holds floats. The scans' coordinates (metres or millimetres,
  // a few hundred samples across) keep 7 significant digits there, far finer
  // than the sample spacing; the crust is computed from those in doubles with
  // exact predicates, so the rounding only makes a slightly different input
  // (measured: bunny and Happy Buddha valid solids either way). A zero
  // normal (none known) is no evidence.
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
  cloud->reserve(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = merged[i].cast<float>();
    p.getNormalVector3fMap() =
        i < normals.size() ? Eigen::Vector3f(normals[i].cast<float>()) : Eigen::Vector3f::Zero();
    p.curvature = 0;
    cloud->push_back(p);
  }
  pcl::PowerCrust<pcl::PointNormal> crust;
  crust.setOptions(options);
  crust.setProgressCallback(progress);
  crust.setInputCloud(cloud);
  CrustOutput out;
  if (!crust.reconstruct(out.solid)) {
    if (crust.getLastError() == powercrust::Cancelled().what()) throw powercrust::Cancelled();
    throw powercrust::Error(crust.getLastError());
  }
  out.result = crust.getSharedResult();
  for (const pcl::PointNormal& p : *cloud) {
    out.samples.push_back(p.getVector3fMap().cast<double>());
    if (!normals.empty()) out.normals.push_back(p.getNormalVector3fMap().cast<double>());
  }
  return out;
}

}  // namespace scan2solid::app
