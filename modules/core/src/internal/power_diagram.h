// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

constexpr std::int32_t kInfinite = -1;

// The regular triangulation of the weighted poles, copied out of CGAL into
// flat arrays so that labeling, crust and power shape need no CGAL headers.
// Cells keep CGAL's convention: the vertices of a finite cell are positively
// oriented, and neighbor i is the cell across the face opposite vertex i.
struct PowerDiagram {
  struct Edge {
    std::int32_t a, b;  // pole indices, both finite
    std::int32_t cell;  // one cell containing the edge
  };

  std::vector<std::array<std::int32_t, 4>> cell_poles;  // kInfinite = infinite vertex
  std::vector<std::array<std::int32_t, 4>> cell_neighbors;
  std::vector<Point> power_vertices;  // per cell; the weighted circumcentre of finite cells
  std::vector<Edge> edges;
  std::vector<std::uint8_t> hidden;   // per pole: no cell (the weighting hid it)
  std::vector<std::uint8_t> on_hull;  // per pole: a vertex of the convex hull
  std::size_t finite_cells = 0;

  bool is_finite(std::size_t cell) const {
    const auto& v = cell_poles[cell];
    return v[0] != kInfinite && v[1] != kInfinite && v[2] != kInfinite && v[3] != kInfinite;
  }
};

// Power diagram of the balls (centers[i], radii[i]): CGAL's regular
// triangulation with the weights radii[i]^2, exact predicates.
PowerDiagram compute_power_diagram(const std::vector<Point>& centers,
                                   const std::vector<double>& radii,
                                   const ProgressCallback& progress);

// Calls visit(cell) for each cell around edge (a, b), starting at the given
// cell, in counter-clockwise order seen from b looking towards a.
template <class Visit>
void circulate_edge(const PowerDiagram& pd, std::int32_t a, std::int32_t b, std::int32_t start,
                    Visit&& visit);

}  // namespace powercrust::internal

#include "internal/power_diagram_circulator.h"
