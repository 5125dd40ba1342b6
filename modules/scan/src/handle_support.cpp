// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/handle_support.h"

#include <algorithm>

namespace powercrust::scan {

// Sites are few (one per handle and per tunnel) against a million points:
// every point is tested against the sites' bounding box first, then each.
std::vector<HandleSupport> handle_support(const std::vector<HandleSite>& sites,
                                          const std::vector<Scan>& scans,
                                          const std::vector<bool>& skip, double reach_factor) {
  std::vector<HandleSupport> out(sites.size());
  if (sites.empty()) return out;
  Eigen::AlignedBox3d reach_box;
  std::vector<double> reach2(sites.size());
  for (std::size_t k = 0; k < sites.size(); ++k) {
    out[k].site = sites[k];
    const double reach = reach_factor * sites[k].radius;
    reach2[k] = reach * reach;
    reach_box.extend(sites[k].center - Point::Constant(reach));
    reach_box.extend(sites[k].center + Point::Constant(reach));
  }
  for (std::size_t i = 0; i < scans.size(); ++i) {
    if (i < skip.size() && skip[i]) continue;
    std::vector<std::size_t> count(sites.size(), 0);
    for (const Point& p : scans[i].world_points()) {
      if (!reach_box.contains(p)) continue;
      for (std::size_t k = 0; k < sites.size(); ++k)
        count[k] += (p - sites[k].center).squaredNorm() <= reach2[k];
    }
    for (std::size_t k = 0; k < sites.size(); ++k)
      if (count[k] > 0) {
        out[k].scans.push_back({i, count[k]});
        out[k].points += count[k];
      }
  }
  for (HandleSupport& h : out)
    std::stable_sort(h.scans.begin(), h.scans.end(),
                     [](const ScanCount& a, const ScanCount& b) { return a.points > b.points; });
  return out;
}

}  // namespace powercrust::scan
