// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>

#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

struct EmbeddingCounts {
  std::size_t pairs_found = 0;  // crossing, touching, degenerate or near triangle pairs
  std::size_t pairs_left = 0;   // after the repair (0 unless it failed)
  std::size_t faces_retriangulated = 0;  // polygons written as triangles instead
};

// The crust exactly as it is written out: vertices rounded to float (the
// precision of PLY and STL), every polygon fanned from its best corner.
// Wherever two of those triangles cross or touch other than along their
// shared edges and vertices (or one has no area), CGAL's local repair
// (Polygon Mesh Processing's remove_self_intersections) replaces the faces
// around the spot, after the edges of a few float steps there are
// collapsed; the polygons it touched come back as triangles. Sheets
// nearer than a tolerance without touching are then pushed apart.
EmbeddingCounts make_crust_embedded(Crust& crust, const ProgressCallback& progress);

}  // namespace powercrust::internal
