// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The "no two triangles cross or touch" part of a valid solid, checked with
// exact predicates (CGAL Polygon Mesh Processing on a Surface_mesh of
// Epick points: the coordinates are doubles, so exact predicates on them
// give the exact answer; no construction is needed to decide).
#include <cstddef>

#include "powercrust/result.h"
#include "shapes.h"

namespace powercrust::test {

struct SelfIntersectionCount {
  // Pairs of triangles that meet anywhere but along their shared edges and
  // vertices: crossing, or touching at a point or along a segment (two
  // vertices at one position that are not one vertex included).
  std::size_t pairs = 0;
  // Triangles of zero area, which no valid solid has.
  std::size_t degenerate = 0;
  // Triangles that did not fit a manifold Surface_mesh (never, for a
  // closed manifold crust); checked by the other surface tests.
  std::size_t not_added = 0;
};

SelfIntersectionCount self_intersections(const TriangleMesh& mesh);

// The crust as written out: every polygon fanned from its first corner.
SelfIntersectionCount self_intersections(const Crust& crust);

// The triangles, in order, that a Surface_mesh takes (with an area, and
// each keeping it manifold): where self_intersections() looks.
TriangleMesh manifold_part(const TriangleMesh& mesh);

}  // namespace powercrust::test
