// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The two kinds of evidence of §5.2 that tie one pole's label to another's,
// shared by the labeling of Fig. 8 and the settling after it.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "internal/pole_set.h"
#include "internal/power_diagram.h"

namespace powercrust::internal {

// A neighbour and how strongly it speaks for (deep intersection) or against
// (opposite pole) the same label.
struct Evidence {
  std::int32_t pole;
  double weight;
};

// Regular-triangulation neighbours whose polar balls intersect deeply, with
// the weight -cos(alpha) = (r1^2 + r2^2 - d^2) / (2 r1 r2) above the
// threshold, as CSR: they should get the same label.
struct DeepNeighbors {
  std::vector<std::size_t> offsets;
  std::vector<Evidence> list;
};
DeepNeighbors deep_neighbors(const PoleSet& poles, const PowerDiagram& diagram, double threshold);

// A sample's other pole q, seen from pole p, with the weight -cos of the
// angle p s q clamped to [0, 1]: the two should get opposite labels.
// pole q is kNoPole where the sample has one pole only.
Evidence opposite_pole(const std::vector<Point>& samples, const PoleSet& poles, std::int32_t p,
                       Index sample);

}  // namespace powercrust::internal
