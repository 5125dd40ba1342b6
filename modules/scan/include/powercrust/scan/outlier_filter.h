// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// Statistical outlier removal (pcl::StatisticalOutlierRemoval): a sample
// goes when its mean distance to its k nearest samples exceeds the mean of
// that over the scan by more than std_multiplier standard deviations. Run
// per scan, before merging, so that the statistics see one scan's density.
// The defaults only drop stray points: scan borders survive.
struct OutlierOptions {
  int k = 16;
  double std_multiplier = 3.0;
};

// The points that pass (order kept). Fewer than k+1 points pass unchanged.
std::vector<Point> remove_outliers(const std::vector<Point>& points,
                                   const OutlierOptions& options = {});
// The same test: the indices of the points that pass, ascending.
std::vector<std::size_t> outlier_free_indices(const std::vector<Point>& points,
                                              const OutlierOptions& options = {});

}  // namespace powercrust::scan
