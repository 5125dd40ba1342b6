// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/pole_set.h"
#include "internal/power_diagram.h"

namespace powercrust::internal {

struct HandleRemovalCounts {
  std::size_t tunnels_filled = 0;  // outer poles relabeled inner
  std::size_t bridges_cut = 0;     // inner poles relabeled outer
};

// Removes handles of the solid that are one polar ball thick: an outer ball
// plugging a tunnel through the inner cells, or an inner ball forming a
// bridge between two parts of the solid that meet elsewhere, when its
// radius is at most size_factor times the local sample spacing. Each flip
// lowers the genus by one and changes nothing else of the topology.
HandleRemovalCounts remove_small_handles(const PoleSet& poles, const PowerDiagram& diagram,
                                         double size_factor, std::vector<PoleLabel>& labels);

// The same on the power diagram of some of the poles: ball b is pole
// ball_pole[b] with radius ball_radii[b] (after an offset) and label
// ball_labels[b].
HandleRemovalCounts remove_small_handles(const PoleSet& poles,
                                         const std::vector<std::int32_t>& ball_pole,
                                         const std::vector<double>& ball_radii,
                                         const PowerDiagram& diagram, double size_factor,
                                         std::vector<PoleLabel>& ball_labels);

}  // namespace powercrust::internal
