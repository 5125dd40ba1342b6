// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

struct CleanupCounts {
  std::size_t vertices_welded = 0;
  std::size_t faces_dropped = 0;       // fewer than 3 distinct corners after welding
  std::size_t faces_split = 0;         // a pinched polygon became several
  std::size_t vertices_duplicated = 0; // to resolve non-manifold vertices
  std::size_t vertices_separated = 0;  // moved off a vertex of another sheet
  std::size_t vertices_dissolved = 0;  // on two faces only, between the same neighbours
};

// Degenerate power vertices: where five or more polar balls meet in one
// point (every sample is such a point) the regular triangulation splits the
// point into several cells whose power vertices differ only by rounding.
// Welds the ends of every crust edge shorter than tolerance, collapses the
// repeated corners this leaves, drops faces with fewer than three corners.
void weld_short_edges(Crust& crust, double tolerance, CleanupCounts& counts);

// Welding can leave a vertex on just two faces, between the same two
// neighbours in both: a bend in the seam between two faces, not a corner of
// the surface. Where it bends into one face, that face is no longer convex
// and its fan triangles overlap the other face; the vertex is removed from
// both (never where a face would drop below three corners or the two
// neighbours are already joined by an edge).
void dissolve_two_face_vertices(Crust& crust, CleanupCounts& counts,
                                const ProgressCallback& progress = {});

// Where inner cells touch only at a vertex, the faces around that vertex
// form several fans; each fan after the first gets its own copy of the
// vertex (OpenMesh's import policy), so the crust is a 2-manifold.
void split_non_manifold_vertices(Crust& crust, CleanupCounts& counts);

// Keeps the vertices some face uses, renumbered in order of first use.
void compact_vertices(Crust& crust);

// Where two sheets of the crust touch at a point (the copies of a split
// vertex, or power vertices of two cells that coincide but share no edge),
// distinct vertices less than gap apart would make faces of the two sheets
// touch. Each such vertex moves by gap towards the centre of its own
// neighbours, into its own sheet, so the sheets part (at most by a tenth of
// the vertex's distance to that centre).
void separate_touching_vertices(Crust& crust, double gap, CleanupCounts& counts,
                                const ProgressCallback& progress = {});

}  // namespace powercrust::internal
