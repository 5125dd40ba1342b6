// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Thinning a mesh for the page only: the vertices in each cell of a cubic
// grid become one (at their mean, with their mean values), and triangles
// and edges that lose a corner go. Linear in the mesh's size and blind to
// topology, which a picture does not need; quadric decimation of a million
// polygons would take the browser's time many times over.
#include <cstddef>

#include "page_mesh.h"

namespace powercrust::report::internal {

// If the mesh has more than max_triangles triangles, replaces it by its
// clustering on the finest grid (tried coarser step by step) that leaves at
// most max_triangles. Returns whether it changed the mesh.
bool cluster_vertices(PageMesh& mesh, std::size_t max_triangles);

}  // namespace powercrust::report::internal
