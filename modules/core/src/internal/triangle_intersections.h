// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

using TriangleIndexPair = std::pair<std::uint32_t, std::uint32_t>;

// Every pair of triangles (indices into `triangles`, first < second) that
// cross or touch other than along the corners they share, decided with
// exact predicates on the coordinates as given. A triangle with collinear
// corners is reported as the pair (t, t). The same pairs as CGAL Polygon
// Mesh Processing's self_intersections() on a manifold mesh, found with a
// grid of boxes instead of its segment tree: crust triangles are of similar
// size, and the grid is several times faster on them. Sorted; runs on the
// worker threads. With `focus` (a flag per triangle), only the pairs with
// at least one flagged triangle: after a local change, the changed
// triangles against all.
//
// With `near`, also the pairs that share no corner, do not meet, and come
// closer than `clearance`: two sheets of the surface that float rounding
// or a tolerance-based check would take for touching.
std::vector<TriangleIndexPair> find_triangle_intersections(
    const std::vector<Point>& vertices, const std::vector<std::array<Index, 3>>& triangles,
    const std::vector<std::uint8_t>* focus = nullptr, double clearance = 0,
    std::vector<TriangleIndexPair>* near = nullptr);

}  // namespace powercrust::internal
