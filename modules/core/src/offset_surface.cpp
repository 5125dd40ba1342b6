// SPDX-License-Identifier: GPL-3.0-or-later
// §7.2 approximate offset surfaces. Growing the inner balls and shrinking
// the outer ones by the same amount moves the crust outward by about that
// amount; the crust of the new power diagram is again a solid's boundary.
#include "internal/ball_refinement.h"

namespace powercrust::internal {

void offset_balls(const std::vector<PoleLabel>& labels, double offset, std::vector<double>& radii,
                  std::vector<std::uint8_t>& keep, RefinementCounts& counts) {
  for (std::size_t p = 0; p < radii.size(); ++p) {
    if (!keep[p]) continue;
    radii[p] += labels[p] == PoleLabel::Inner ? offset : -offset;
    if (radii[p] <= 0) {
      keep[p] = 0;
      ++counts.dropped_by_offset;
    }
  }
}

}  // namespace powercrust::internal
