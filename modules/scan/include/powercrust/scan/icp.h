// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/matches.h"

namespace powercrust::scan {

// Point-to-plane ICP with a shrinking match distance: it starts wide enough
// to catch a pose a few millimetres off and ends at the overlap distance,
// where only true overlap remains.
struct IcpSettings {
  double start_distance = 0;  // first match gate (world units)
  double end_distance = 0;    // final match gate
  int max_iterations = 30;
  // Converged when one step moves no sample more than this (world units).
  double min_motion = 0;
  double min_normal_cos = 0.5;
};

struct IcpOutcome {
  Pose pose;  // new pose of the aligned scan
  int iterations = 0;
  std::size_t matches = 0;  // in the last iteration
};

// Aligns scan `source` (its `samples`) to the scans `targets`, which stay
// where scans.poses puts them; starts from scans.poses[source].
IcpOutcome align_scan(const ScanGeometry& scans, std::size_t source,
                      const std::vector<std::size_t>& samples,
                      const std::vector<std::size_t>& targets, const IcpSettings& settings);

}  // namespace powercrust::scan
