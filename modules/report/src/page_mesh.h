// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Meshes as the page draws them: float positions, triangles, lone edges and
// per-vertex values, flat arrays ready for three.js BufferGeometry.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/result.h"

namespace powercrust::report::internal {

struct PageMesh {
  std::vector<float> positions;                // x y z per vertex
  std::vector<std::uint32_t> triangles;        // 3 vertex indices each
  std::vector<std::uint32_t> edges;            // 2 vertex indices each
  std::vector<std::vector<float>> values;      // each: one per vertex
  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// The crust's polygons fanned into triangles (they are convex); values are
// the vertex properties thickness and lfs, each empty if the mesh lacks it.
PageMesh crust_page_mesh(const mesh::PolyMesh& crust);

// The power shape: vertices at the inner pole centres, values = {radius}.
PageMesh medial_axis_page_mesh(const Result& result);

// At most `limit` of the points, evenly spread through the list.
std::vector<float> thinned_points(const std::vector<Point>& points, std::size_t limit);

}  // namespace powercrust::report::internal
