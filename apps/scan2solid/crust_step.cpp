// SPDX-License-Identifier: GPL-3.0-or-later
#include "crust_step.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "pcl/surface/power_crust.h"
#include "powercrust/error.h"

namespace scan2solid::app {

namespace {

template <typename PointT>
CrustOutput crust_of(typename pcl::PointCloud<PointT>::Ptr cloud,
                     const powercrust::Options& options,
                     const powercrust::ProgressCallback& progress) {
  pcl::PowerCrust<PointT> crust;
  crust.setOptions(options);
  crust.setProgressCallback(progress);
  crust.setInputCloud(cloud);
  CrustOutput out;
  if (!crust.reconstruct(out.solid)) {
    if (crust.getLastError() == powercrust::Cancelled().what()) throw powercrust::Cancelled();
    throw powercrust::Error(crust.getLastError());
  }
  out.result = crust.getSharedResult();
  return out;
}

}  // namespace

CrustOutput crust_of_merged_scans(const std::vector<powercrust::Point>& merged,
                                  const std::vector<powercrust::Point>& normals,
                                  const powercrust::Options& options,
                                  const powercrust::ProgressCallback& progress) {
  // A PCL cloud holds floats. The scans' coordinates (metres or millimetres,
  // a few hundred samples across) keep 7 significant digits there, far finer
  // than the sample spacing; the crust is computed from those in doubles with
  // exact predicates, so the rounding only makes a slightly different input
  // (measured: bunny and Happy Buddha valid solids either way).
  if (normals.empty()) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->reserve(merged.size());
    for (const powercrust::Point& p : merged)
      cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
    return crust_of<pcl::PointXYZ>(cloud, options, progress);
  }
  pcl::PointCloud<pcl::PointNormal>::Ptr cloud(new pcl::PointCloud<pcl::PointNormal>);
  cloud->reserve(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() = merged[i].cast<float>();
    p.getNormalVector3fMap() = normals[i].cast<float>();
    p.curvature = 0;
    cloud->push_back(p);
  }
  return crust_of<pcl::PointNormal>(cloud, options, progress);
}

}  // namespace scan2solid::app
