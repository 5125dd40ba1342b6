// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/outlier_filter.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>

#include "powercrust/error.h"

namespace powercrust::scan {

std::vector<Point> remove_outliers(const std::vector<Point>& points,
                                   const OutlierOptions& options) {
  if (options.k < 1 || !(options.std_multiplier > 0))
    throw powercrust::Error("outlier filter needs k >= 1 and a positive std multiplier");
  if (points.size() <= std::size_t(options.k)) return points;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for (const Point& p : points)
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> filter;
  filter.setInputCloud(cloud);
  filter.setMeanK(options.k);
  filter.setStddevMulThresh(options.std_multiplier);
  pcl::Indices kept;
  filter.filter(kept);  // indices, so the double coordinates are kept as they are
  std::vector<Point> out;
  out.reserve(kept.size());
  for (auto i : kept) out.push_back(points[std::size_t(i)]);
  return out;
}

}  // namespace powercrust::scan
