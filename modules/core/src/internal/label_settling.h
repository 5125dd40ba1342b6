// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/label_evidence.h"

namespace powercrust::internal {

// After Fig. 8 (not in the paper): every pole weighs all its evidence under
// the final labels, and a pole outvoted takes the other label, until none
// is (options: Options::settle_labels). Balls touching the box and cells on
// the hull stay outer.
// `normals`: empty, or per sample an outward unit normal (zero: unknown);
// each of the four samples on a pole's ball then also votes for the side
// its normal puts the pole on, with weight |normal_cosine| (Options::normal_use).
void settle_labels(const std::vector<Point>& samples, const PoleSet& poles,
                   const PowerDiagram& diagram, const DeepNeighbors& deep,
                   const std::vector<Point>& normals, std::vector<PoleLabel>& labels);

}  // namespace powercrust::internal
