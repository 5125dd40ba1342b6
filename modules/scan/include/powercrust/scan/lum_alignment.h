// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/matches.h"

namespace powercrust::scan {

// Point pairs between two scans: the graph edges of a global alignment.
struct ScanPair {
  std::size_t first = 0, second = 0;
  std::vector<Match> forward;   // samples of `first` -> nearest in `second`
  std::vector<Match> backward;  // samples of `second` -> nearest in `first`
};

// One solve of Lu & Milios' global registration (pcl::registration::LUM) over
// the pairs: returns for every scan the world-frame correction to apply on
// the left of its pose. The anchor's correction is the identity. Scans in no
// pair (or not reached from the anchor) are also left as they are.
std::vector<Pose> lum_corrections(const ScanGeometry& scans, const std::vector<ScanPair>& pairs,
                                  std::size_t anchor, int iterations);

}  // namespace powercrust::scan
