// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Simultaneous registration of all scans (Neugebauer 1997, Pulli 1999): one
// point-to-plane least-squares problem over every overlapping pair, in both
// directions, solved for all poses at once with the anchor held fixed.
//
// Why not rounds of "each scan against its neighbours": each such ICP
// minimises its own scan's distances only, so the rounds are a game, not the
// descent of one objective, and on a turntable ring they drift. Measured on
// the Happy Buddha's 15 scans from its .conf: 3 rounds move scans 0.61 mm,
// 10 rounds 1.99 mm and 40 rounds 11 mm, with the residuals rising.
#include <cstddef>
#include <functional>
#include <vector>

#include "powercrust/scan/matches.h"
#include "powercrust/scan/overlap_graph.h"

namespace powercrust::scan {

struct JointSettings {
  std::size_t anchor = 0;  // keeps its pose
  int max_iterations = 50;
  // Matches start at start_distance and shrink towards end_distance (3x the
  // median match distance, never below end_distance), as in align_scan.
  double start_distance = 0, end_distance = 0;
  double min_normal_cos = 0.5;
  // Converged when an iteration moves no sample farther (world units).
  double min_motion = 0;
  unsigned threads = 0;  // for the matching (0: all cores); same poses for any count
};

struct JointOutcome {
  std::vector<Pose> poses;
  int iterations = 0;
};

// Aligns every scan reached from the anchor through `graph` to all its
// neighbours at once; the others keep their poses. samples[i] lists the
// samples of scan i that are matched. `step(iteration)` is called after
// each iteration.
JointOutcome joint_alignment(const std::vector<ScanSurface>& surfaces, std::vector<Pose> poses,
                             const std::vector<std::vector<std::size_t>>& samples,
                             const OverlapGraph& graph, const JointSettings& settings,
                             const std::function<void(int)>& step = {});

}  // namespace powercrust::scan
