// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Poses for scans that have none (a folder of scans, no .conf): every pair
// (or, with a turntable hint, every neighbouring pair) is aligned coarsely
// from FPFH features (coarse_alignment.h), each result is refined by
// point-to-plane ICP at full resolution and kept when the two scans then
// overlap; the maximum spanning tree of the kept pairs (pose_graph.h)
// places the scans. The registration (registration.h) refines from there.
#include <cstddef>
#include <string>
#include <vector>

#include "powercrust/scan/coarse_alignment.h"
#include "powercrust/scan/pose_graph.h"
#include "powercrust/scan/icp.h"
#include "powercrust/scan/scan.h"
#include "powercrust/scan/stage.h"

namespace powercrust::scan {

struct PoseSearchOptions {
  CoarseOptions coarse;
  // A pair is kept when this fraction of one scan's samples lies within
  // overlap_gate x spacing of the other after its ICP (as registration.h).
  double min_overlap = 0.1;
  double overlap_gate = 4;
  // ... and when their median point-to-plane residual there is at most
  // this x spacing. Measured on the bunny's 45 pairs: pairs the conf says
  // overlap came out at 0.15-0.28 x spacing, wrong matches that still
  // overlapped 11-38 % at 0.95-2.0 x spacing.
  double max_residual = 0.5;
  double icp_start_gate = 16;  // ICP's first match distance, x spacing
  int icp_iterations = 40;
  std::size_t icp_samples = 2000;
  IcpMethod icp_method = IcpMethod::Own;  // see icp.h
  // Turntable sequence (scans in turn order, one step of this many degrees
  // apart): only neighbouring scans are paired, and a coarse match counts
  // only if it turns by the step (within step_tolerance degrees); the best
  // one's axis is then tried for every neighbouring pair. 0: no hint.
  double turntable_degrees = 0;
  // Scans the tree does not reach get their pairs tried again with this
  // many RANSAC samples (the bunny's and Buddha's pairs mostly match with
  // the first 1000; the Buddha's 216-degree scan needed 20000).
  int retry_iterations = 20000;
  double step_tolerance = 10;
  // Worker threads for the scans' trees and features and the pairs'
  // verifying ICP (0: all cores). The poses found are the same for any count.
  unsigned threads = 0;
};

struct PoseSearchReport {
  PoseTree tree;                // poses relative to the anchor's frame
  std::vector<PairEdge> edges;  // the verified pairs
  std::size_t pairs_tried = 0;
  double spacing = 0, voxel = 0;
  std::vector<std::string> notes;
};

// Sets scans[i].pose for every scan the tree reaches: pose of the anchor is
// kept (its initial pose: identity without a .conf), the others relative to
// it. Scans it does not reach keep their pose and are listed as unplaced.
PoseSearchReport find_poses(std::vector<Scan>& scans, std::size_t anchor,
                            const PoseSearchOptions& options = {},
                            const StageProgress& progress = {});

}  // namespace powercrust::scan
