// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/label_evidence.h"
#include "internal/normal_evidence.h"

namespace powercrust::internal {

// After Fig. 8 (not in the paper): every pole weighs all its evidence under
// the final labels, and a pole outvoted takes the other label, until none
// is (options: Options::settle_labels). Balls touching the box and cells on
// the hull stay outer.
// `normal_votes`: empty, or what the normals say of each pole
// (normal_evidence.h, Options::normal_use), added to its evidence.
void settle_labels(const std::vector<Point>& samples, const PoleSet& poles,
                   const PowerDiagram& diagram, const DeepNeighbors& deep,
                   const NormalVotes& normal_votes, std::vector<PoleLabel>& labels);

}  // namespace powercrust::internal
