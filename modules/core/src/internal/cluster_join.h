// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What joining a cluster of cells to a grown set of cells does to the
// topology of their union, read off the regular triangulation (the nerve of
// the cells) around the cluster alone.
#include <cstdint>
#include <vector>

#include "internal/power_diagram.h"
#include "internal/power_diagram_stars.h"

namespace powercrust::internal {

struct ClusterJoin {
  // Euler characteristic gained: the simplices with a vertex in the cluster
  // and every vertex in the cluster or the grown set, signed by dimension.
  long euler_change = 0;
  std::vector<std::int32_t> grown_neighbours;  // sorted
  // The cluster's neighbours in neither set, in parts joined by edges of
  // the cells around the cluster: parts that may come apart when it joins.
  std::size_t outside_parts = 0;
};

// `cluster` is sorted and joined by edges of the triangulation; `grown` is
// indexed by vertex, the infinite vertex last.
ClusterJoin cluster_join(const PowerDiagram& diagram, const Stars& stars, std::int32_t infinite,
                         const std::vector<std::int32_t>& cluster,
                         const std::vector<std::uint8_t>& grown);

}  // namespace powercrust::internal
