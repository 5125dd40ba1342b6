// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "internal/label_evidence.h"

namespace powercrust::internal {

struct SettlingCounts {
  std::size_t poles_flipped = 0;  // flips made (a pole may flip back later)
  int rounds = 0;                 // sweeps made, the last one flipping nothing
};

// After Fig. 8 (not in the paper): every pole weighs all its evidence under
// the final labels, and a pole outvoted takes the other label, until none
// is (options: Options::settle_labels). Balls touching the box and cells on
// the hull stay outer.
SettlingCounts settle_labels(const std::vector<Point>& samples, const PoleSet& poles,
                             const PowerDiagram& diagram, const DeepNeighbors& deep,
                             std::vector<PoleLabel>& labels);

}  // namespace powercrust::internal
