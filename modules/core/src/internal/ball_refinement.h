// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The balls after labeling, before the final power diagram: §6.2 drops
// the doubtful poles of sharp edges, §7.2 offsets the radii, §7.3 removes
// unstable and redundant balls. Labels stay.
#include <vector>

#include "internal/pole_set.h"
#include "internal/power_diagram.h"

namespace powercrust::internal {

struct RefinementCounts {
  std::size_t dropped_by_offset = 0;
  std::size_t unstable = 0;
  std::size_t redundant = 0;
  std::size_t same_side = 0;
};

// §6.2 sharp corners: a sample whose two poles got the same label loses its
// second pole (keep[p] = 0), unless that ball reaches the box.
void drop_same_side_poles(const PoleSet& poles, const std::vector<PoleLabel>& labels,
                          std::vector<std::uint8_t>& keep, RefinementCounts& counts);

// §7.2: inner radii + offset, outer radii - offset; balls left with radius
// <= 0 are dropped (keep[p] = 0).
void offset_balls(const std::vector<PoleLabel>& labels, double offset, std::vector<double>& radii,
                  std::vector<std::uint8_t>& keep, RefinementCounts& counts);

// §7.3: a ball is unstable when the samples on its surface are all within
// epsilon of each other.
void remove_unstable_balls(const PoleSet& poles, const std::vector<Point>& samples,
                           double epsilon, std::vector<std::uint8_t>& keep,
                           RefinementCounts& counts);

// §7.3: largest first, a same-label neighbour contained in the ball grown by
// delta is removed, and its neighbours are then tried against the same ball.
void remove_redundant_balls(const std::vector<Point>& centers, const std::vector<double>& radii,
                            const std::vector<PoleLabel>& labels, const PowerDiagram& diagram,
                            double delta, std::vector<std::uint8_t>& keep,
                            RefinementCounts& counts);

}  // namespace powercrust::internal
