// SPDX-License-Identifier: GPL-3.0-or-later
// Step 6 of §5: the power shape, the part of the regular triangulation that
// connects inner poles (§3.4): an approximation of the interior medial axis.
#include "internal/power_shape.h"

namespace powercrust::internal {
namespace {

bool inner(const std::vector<PoleLabel>& labels, std::int32_t pole) {
  return pole != kInfinite && labels[pole] == PoleLabel::Inner;
}

// Is edge (a, b) a side of a triangle whose third corner is inner too?
bool in_inner_triangle(const PowerDiagram& pd, const std::vector<PoleLabel>& labels,
                       const PowerDiagram::Edge& e) {
  bool found = false;
  circulate_edge(pd, e.a, e.b, e.cell, [&](std::int32_t cell) {
    for (std::int32_t v : pd.cell_poles[cell])
      if (v != e.a && v != e.b && inner(labels, v)) found = true;
  });
  return found;
}

}  // namespace

PowerShape extract_power_shape(const PowerDiagram& pd, const std::vector<PoleLabel>& labels,
                               const ProgressCallback& progress) {
  if (progress) progress(Phase::PowerShape, 0.0);
  PowerShape shape;
  std::vector<std::int32_t> vertex_of_pole(labels.size(), -1);
  for (std::size_t p = 0; p < labels.size(); ++p)
    if (labels[p] == PoleLabel::Inner && !pd.hidden[p]) {
      vertex_of_pole[p] = static_cast<std::int32_t>(shape.vertex_pole.size());
      shape.vertex_pole.push_back(static_cast<Index>(p));
    }
  // Each triangle is the common face of two cells: take it from the cell
  // with the smaller index.
  for (std::size_t c = 0; c < pd.cell_poles.size(); ++c) {
    const auto& v = pd.cell_poles[c];
    for (int i = 0; i < 4; ++i) {
      if (static_cast<std::size_t>(pd.cell_neighbors[c][i]) < c) continue;
      const std::int32_t a = v[(i + 1) % 4], b = v[(i + 2) % 4], d = v[(i + 3) % 4];
      if (!inner(labels, a) || !inner(labels, b) || !inner(labels, d)) continue;
      shape.triangles.push_back({Index(vertex_of_pole[a]), Index(vertex_of_pole[b]),
                                 Index(vertex_of_pole[d])});
    }
  }
  if (progress) progress(Phase::PowerShape, 0.5);
  for (const auto& e : pd.edges)
    if (inner(labels, e.a) && inner(labels, e.b) && !in_inner_triangle(pd, labels, e))
      shape.edges.push_back({Index(vertex_of_pole[e.a]), Index(vertex_of_pole[e.b])});
  if (progress) progress(Phase::PowerShape, 1.0);
  return shape;
}

}  // namespace powercrust::internal
