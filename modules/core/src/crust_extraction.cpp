// SPDX-License-Identifier: GPL-3.0-or-later
// Step 5 of §5: the power crust. Every regular-triangulation edge from an
// inner to an outer pole is dual to one power-diagram face; its corners are
// the power vertices of the cells around the edge. Walking the cells
// counter-clockwise seen from the outer pole orients the face outward. One
// crust vertex per cell, shared by all faces around it, makes the crust
// closed and manifold by construction: each power vertex is shared by exactly
// four cells, so the faces around it form a single fan.
#include <algorithm>

#include "internal/crust_extraction.h"
#include "internal/progress_ticker.h"

namespace powercrust::internal {

Crust extract_crust(const PowerDiagram& pd, const std::vector<PoleLabel>& labels,
                    const FaceFilter& omit, std::size_t& faces_dropped,
                    std::size_t& faces_omitted, const ProgressCallback& progress) {
  if (progress) progress(Phase::Crust, 0.0);
  Crust crust;
  std::vector<std::int32_t> vertex_of_cell(pd.cell_poles.size(), -1);
  std::vector<Index> corners;
  faces_dropped = faces_omitted = 0;
  ProgressTicker ticker(progress, Phase::Crust, 0.01, 0.49, pd.edges.size(), kLoopStride);
  for (const auto& e : pd.edges) {
    ticker.step();
    if (labels[e.a] == labels[e.b]) continue;
    const bool a_inner = labels[e.a] == PoleLabel::Inner;
    const std::int32_t inner = a_inner ? e.a : e.b, outer = a_inner ? e.b : e.a;
    if (omit && omit(inner, outer)) {
      ++faces_omitted;
      continue;
    }
    corners.clear();
    bool bounded = true;
    circulate_edge(pd, inner, outer, e.cell, [&](std::int32_t cell) {
      bounded &= pd.is_finite(cell);
      if (vertex_of_cell[cell] < 0) {
        vertex_of_cell[cell] = static_cast<std::int32_t>(crust.vertices.size());
        crust.vertices.push_back(pd.power_vertices[cell]);
      }
      corners.push_back(static_cast<Index>(vertex_of_cell[cell]));
    });
    // An inner pole is never on the hull, so an unbounded face means the
    // labels were inconsistent; it cannot be part of a closed crust.
    if (!bounded || corners.size() < 3) {
      ++faces_dropped;
      continue;
    }
    crust.faces.add(corners.data(), corners.data() + corners.size());
    crust.inner_pole.push_back(static_cast<Index>(inner));
    crust.outer_pole.push_back(static_cast<Index>(outer));
  }
  // Not 1.0: the cleanup (crust_cleanup.cpp, called by reconstruct.cpp) is
  // the rest of the phase and ends it.
  if (progress) progress(Phase::Crust, 0.5);
  return crust;
}

}  // namespace powercrust::internal
