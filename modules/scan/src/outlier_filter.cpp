// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/outlier_filter.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/point_types.h>

#include "powercrust/error.h"

namespace powercrust::scan {

std::vector<std::size_t> outlier_free_indices(const std::vector<Point>& points,
                                              const OutlierOptions& options) {
  if (options.k < 1 || !(options.std_multiplier > 0))
    throw powercrust::Error("outlier filter needs k >= 1 and a positive std multiplier");
  std::vector<std::size_t> out;
  if (points.size() <= std::size_t(options.k)) {
    for (std::size_t i = 0; i < points.size(); ++i) out.push_back(i);
    return out;
  }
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
  out.reserve(kept.size());
  for (auto i : kept) out.push_back(std::size_t(i));
  return out;
}

std::vector<Point> remove_outliers(const std::vector<Point>& points,
                                   const OutlierOptions& options) {
  std::vector<Point> out;
  for (std::size_t i : outlier_free_indices(points, options)) out.push_back(points[i]);
  return out;
}

}  // namespace powercrust::scan
