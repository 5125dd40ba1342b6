// SPDX-License-Identifier: GPL-3.0-or-later
// Stray pieces (not in the paper). A scan's outliers become floaters and its
// noise becomes bubbles: tiny separate pieces of the solid, or tiny voids
// inside it. A piece is a connected set of same-label cells of the power
// diagram (cells joined by a power face, i.e. a regular-triangulation edge);
// relabeling a whole piece removes it and leaves every other piece as it
// was, so the output stays the power crust of a labeling.
//
// A piece's volume comes from its boundary by the divergence theorem: the
// crust faces of an inner piece are exactly the power faces between its
// cells and outer cells, oriented outward, so the signed volumes of their
// fans sum to its volume. No cell volume is ever built.
#include <algorithm>

#include "internal/progress_ticker.h"
#include "internal/stray_pieces.h"
#include "internal/union_find.h"

namespace powercrust::internal {
namespace {

// Pieces of one label: the union of same-label cells sharing a power face.
UnionFind same_label_pieces(const PowerDiagram& pd, const std::vector<PoleLabel>& labels) {
  UnionFind uf(labels.size());
  for (const auto& e : pd.edges)
    if (labels[e.a] == labels[e.b]) uf.unite(e.a, e.b);
  return uf;
}

// Outer pieces that reach neither the box nor the hull: enclosed by the solid.
std::vector<std::uint8_t> enclosed_outer_roots(const PoleSet& poles, const PowerDiagram& pd,
                                               const std::vector<PoleLabel>& labels,
                                               UnionFind& uf) {
  std::vector<std::uint8_t> open(labels.size(), 0), enclosed(labels.size(), 0);
  for (std::size_t p = 0; p < labels.size(); ++p)
    if (labels[p] == PoleLabel::Outer && (poles.touches_box[p] || pd.on_hull[p]))
      open[uf.find(static_cast<std::uint32_t>(p))] = 1;
  for (std::size_t p = 0; p < labels.size(); ++p)
    if (labels[p] == PoleLabel::Outer && !pd.hidden[p]) {
      const auto root = uf.find(static_cast<std::uint32_t>(p));
      enclosed[root] = !open[root];
    }
  return enclosed;
}

// Per root of an inner piece: the volume its crust faces enclose.
std::vector<double> inner_piece_volumes(const PowerDiagram& pd,
                                        const std::vector<PoleLabel>& labels,
                                        const Point& o, UnionFind& uf,
                                        const ProgressCallback& progress) {
  std::vector<double> volume(labels.size(), 0.0);
  ProgressTicker ticker(progress, Phase::Labeling, 0.8, 0.99, pd.edges.size(), kLoopStride);
  for (const auto& e : pd.edges) {
    ticker.step();
    if (labels[e.a] == labels[e.b]) continue;
    const bool a_inner = labels[e.a] == PoleLabel::Inner;
    const std::int32_t inner = a_inner ? e.a : e.b, outer = a_inner ? e.b : e.a;
    bool bounded = true;
    int corner = 0;
    Point first, previous;
    double six_volume = 0.0;
    circulate_edge(pd, inner, outer, e.cell, [&](std::int32_t cell) {
      bounded &= pd.is_finite(cell);
      const Point v = pd.power_vertices[cell] - o;
      if (corner == 0) first = v;
      if (corner >= 2) six_volume += first.dot(previous.cross(v));
      previous = v;
      ++corner;
    });
    if (bounded) volume[uf.find(static_cast<std::uint32_t>(inner))] += six_volume / 6.0;
  }
  return volume;
}

void relabel_pieces(const std::vector<std::uint8_t>& chosen_root, PoleLabel from, PoleLabel to,
                    Repair::Kind kind, UnionFind& uf, std::vector<PoleLabel>& labels,
                    std::vector<Repair>& repairs) {
  for (std::size_t p = 0; p < labels.size(); ++p)
    if (labels[p] == from && chosen_root[uf.find(static_cast<std::uint32_t>(p))]) {
      labels[p] = to;
      repairs.push_back({kind, static_cast<Index>(p)});
    }
}

std::size_t count_roots(const std::vector<std::uint8_t>& chosen_root) {
  return static_cast<std::size_t>(std::count(chosen_root.begin(), chosen_root.end(), 1));
}

}  // namespace

StrayPieceCounts remove_stray_pieces(const PoleSet& poles, const PowerDiagram& pd,
                                     const Point& reference, const Options& options,
                                     std::vector<PoleLabel>& labels,
                                     std::vector<Repair>& repairs,
                                     const ProgressCallback& progress) {
  StrayPieceCounts counts;
  if (labels.empty()) return counts;
  UnionFind uf = same_label_pieces(pd, labels);
  if (!options.keep_voids) {
    const auto enclosed = enclosed_outer_roots(poles, pd, labels, uf);
    counts.voids_filled = count_roots(enclosed);
    if (counts.voids_filled > 0) {
      relabel_pieces(enclosed, PoleLabel::Outer, PoleLabel::Inner, Repair::Kind::VoidFilled, uf,
                     labels, repairs);
      uf = same_label_pieces(pd, labels);
    }
  }
  if (options.min_component_volume <= 0) return counts;
  const auto volume = inner_piece_volumes(pd, labels, reference, uf, progress);
  const double largest = *std::max_element(volume.begin(), volume.end());
  std::vector<std::uint8_t> small(labels.size(), 0);
  for (std::size_t p = 0; p < labels.size(); ++p)
    if (labels[p] == PoleLabel::Inner && !pd.hidden[p]) {
      const auto root = uf.find(static_cast<std::uint32_t>(p));
      small[root] = volume[root] < options.min_component_volume * largest;
    }
  counts.components_removed = count_roots(small);
  relabel_pieces(small, PoleLabel::Inner, PoleLabel::Outer, Repair::Kind::ComponentRemoved, uf,
                 labels, repairs);
  return counts;
}

}  // namespace powercrust::internal
