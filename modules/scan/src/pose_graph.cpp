// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/pose_graph.h"

namespace powercrust::scan {

PoseTree spanning_pose_tree(std::size_t n, const std::vector<PairEdge>& edges, std::size_t anchor) {
  PoseTree tree;
  tree.poses.assign(n, Pose::Identity());
  tree.placed.assign(n, false);
  tree.parent.assign(n, n);
  tree.overlap.assign(n, 0);
  if (anchor >= n) return tree;
  tree.placed[anchor] = true;
  tree.parent[anchor] = anchor;
  for (std::size_t added = 1; added < n; ++added) {
    // The best edge from a placed scan to an unplaced one (n is small).
    const PairEdge* best = nullptr;
    bool forward = true;  // best->source is the unplaced end
    for (const PairEdge& e : edges) {
      const bool source_new = !tree.placed[e.source] && tree.placed[e.target];
      const bool target_new = tree.placed[e.source] && !tree.placed[e.target];
      if ((source_new || target_new) && (!best || e.overlap > best->overlap))
        best = &e, forward = source_new;
    }
    if (!best) break;
    const std::size_t child = forward ? best->source : best->target;
    const std::size_t parent = forward ? best->target : best->source;
    const Pose child_to_parent =
        forward ? best->source_to_target : Pose(best->source_to_target.inverse());
    tree.poses[child] = tree.poses[parent] * child_to_parent;
    tree.placed[child] = true;
    tree.parent[child] = parent;
    tree.overlap[child] = best->overlap;
  }
  return tree;
}

}  // namespace powercrust::scan
