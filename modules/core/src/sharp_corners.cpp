// SPDX-License-Identifier: GPL-3.0-or-later
// §6.2 sharp corners, after labeling. The skinnyness test catches samples
// whose Voronoi cell is not skinny; a sample right at a sharp edge can pass
// it with a normal estimated across the edge, keeping a small pole in the
// edge that the labeling gives the same label as its first pole (inside a
// convex edge, a ball sticking out of both faces, called outer). Fig. 8
// assumes a sample's poles lie on opposite sides, so the second one, the
// one in doubt, goes, and the balls of the faces on either side meet at the
// edge instead of stopping short of it (measured on a 20k cube: the edges'
// worst point 0.92 spacings from the crust without this pass, 0.05-0.13
// with it). Dropping a ball can join two sheets of a thin part; reconstruct
// removes such handles again on the new power diagram.
#include "internal/ball_refinement.h"

namespace powercrust::internal {

void drop_same_side_poles(const PoleSet& poles, const std::vector<PoleLabel>& labels,
                          std::vector<std::uint8_t>& keep, RefinementCounts& counts) {
  for (const auto& sp : poles.sample_poles) {
    if (sp[0] == kNoPole || sp[1] == kNoPole || labels[sp[0]] != labels[sp[1]]) continue;
    // The first pole is the farthest Voronoi vertex, the second only the
    // farthest on the other side. A ball reaching the box stays, so that
    // the inner cells stay bounded.
    const std::int32_t doubtful = sp[1];
    if (!keep[doubtful] || poles.touches_box[doubtful]) continue;
    keep[doubtful] = 0;
    ++counts.same_side;
  }
}

}  // namespace powercrust::internal
