// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/label_evidence.h"

namespace powercrust::internal {

// §5.2, Fig. 8: greedy inner/outer labeling by a priority queue of beliefs.
std::vector<PoleLabel> label_poles(const std::vector<Point>& samples, const PoleSet& poles,
                                   const PowerDiagram& diagram, const DeepNeighbors& deep,
                                   const ProgressCallback& progress);

}  // namespace powercrust::internal
