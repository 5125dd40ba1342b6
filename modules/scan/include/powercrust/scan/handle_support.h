// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Which scans saw the surface where the solid keeps a handle: a handle that
// only one scan, or none, sampled around its thinnest ball is suspect (a
// misaligned scan, a gap between scans); one that several scans sampled is
// the object's.
#include <cstddef>
#include <vector>

#include "powercrust/result.h"
#include "powercrust/scan/scan.h"

namespace powercrust::scan {

struct ScanCount {
  std::size_t scan = 0;    // index into the scans given
  std::size_t points = 0;  // of its points within reach of the site
};

struct HandleSupport {
  HandleSite site;
  std::vector<ScanCount> scans;  // the scans with points within reach, most points first
  std::size_t points = 0;        // all of them
};

// For each site, the points of each scan (world frame, at its pose) within
// reach_factor x the site's ball radius of the ball's centre. Scans with
// `skip[i]` set (left out of the merge) count for nothing; skip may be empty.
std::vector<HandleSupport> handle_support(const std::vector<HandleSite>& sites,
                                          const std::vector<Scan>& scans,
                                          const std::vector<bool>& skip = {},
                                          double reach_factor = 2.0);

}  // namespace powercrust::scan
