// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cmath>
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
// With `near`, also the pairs that share no corner, do not meet, and are
// not separated by more than `clearance` along any of the 17 axes of the
// separating axis test (widest_gap below; a lower bound of their distance):
// two sheets of the surface that float rounding or a tolerance-based check
// would take for touching.
std::vector<TriangleIndexPair> find_triangle_intersections(
    const std::vector<Point>& vertices, const std::vector<std::array<Index, 3>>& triangles,
    const std::vector<std::uint8_t>* focus = nullptr, double clearance = 0,
    std::vector<TriangleIndexPair>* near = nullptr);

// The widest gap between two triangles along the axes that separate
// disjoint triangles: both normals, the 9 cross products of their edges,
// and each triangle's 3 in-plane edge normals. `axis` is a unit vector with
// a on its far side; `gap` is negative where the triangles overlap along
// every axis (they meet). A lower bound of their distance, equal to it when
// the closest points are a corner and a face or two edges.
struct WidestGap {
  Point axis = Point::Zero();
  double gap = -INFINITY;
};
WidestGap widest_gap(const std::array<Point, 3>& a, const std::array<Point, 3>& b);

// A set of triangles and the pairs find_triangle_intersections gave for it
// (with `near` at some clearance).
struct TriangleContacts {
  std::vector<TriangleIndexPair> meeting, near;
};
struct TriangleSoup {
  const std::vector<Point>& vertices;
  const std::vector<std::array<Index, 3>>& triangles;
};

// What find_triangle_intersections(after, no focus, clearance, &near)
// gives, found from the pairs of an earlier set: a triangle of `after`
// whose corners stand where corners of `before` stood, joined as one of
// its triangles was, keeps that triangle's pairs among such triangles; the
// others are tested against all. A corner counts as the same only where no
// other corner of either set shares its coordinates, so the corners two
// kept triangles share are the ones they shared before. After a local
// repair, the work of the check is the changed part's, not the surface's.
TriangleContacts updated_triangle_intersections(const TriangleSoup& before, const TriangleContacts& found_before,
                                                const TriangleSoup& after, double clearance);

}  // namespace powercrust::internal
