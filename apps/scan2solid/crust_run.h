// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The power crust of the merged scans through pcl::PowerCrust (modules/pcl):
// the app runs the same PCL chain a library user would.
#include <vector>

#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace scan2solid::app {

// Throws what the reconstruction failed with: powercrust::Cancelled,
// std::bad_alloc, or powercrust::Error with the library's message.
powercrust::Result reconstruct_merged(const std::vector<powercrust::Point>& merged,
                                      const powercrust::Options& options,
                                      const powercrust::ProgressCallback& progress);

}  // namespace scan2solid::app
