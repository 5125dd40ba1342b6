// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The pose graph of scans without poses: which pairs were aligned, and the
// spanning tree of the best-overlapping pairs that places every scan.
#include <cstddef>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// A verified pairwise alignment: source frame -> target frame.
struct PairEdge {
  std::size_t source = 0, target = 0;
  Pose source_to_target = Pose::Identity();
  double overlap = 0;  // fraction of samples within the overlap distance (the larger side)
  double residual = 0;  // median point-to-plane distance over the overlap
};

struct PoseTree {
  std::vector<Pose> poses;         // scan frame -> anchor's frame (identity for the anchor)
  std::vector<bool> placed;        // reached from the anchor
  std::vector<std::size_t> parent; // the scan it was placed against (itself for the anchor)
  std::vector<double> overlap;     // of that edge (0 for the anchor and unplaced scans)
};

// The maximum spanning tree (by overlap) from the anchor over the edges
// (Prim's algorithm): each scan is placed against the best overlap that
// connects it, so one doubtful pair never decides a pose a better one can.
// Scans no edge reaches stay unplaced.
PoseTree spanning_pose_tree(std::size_t scans, const std::vector<PairEdge>& edges,
                            std::size_t anchor);

}  // namespace powercrust::scan
