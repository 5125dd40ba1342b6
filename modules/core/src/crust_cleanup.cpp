// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>

#include "internal/crust_cleanup.h"
#include "internal/union_find.h"

namespace powercrust::internal {
namespace {

// Splits a closed corner sequence at repeated vertices into simple cycles;
// cycles of fewer than three corners are discarded.
void simple_cycles(const std::vector<Index>& corners, std::vector<std::vector<Index>>& out) {
  std::vector<Index> stack;
  for (Index v : corners) {
    auto again = std::find(stack.begin(), stack.end(), v);
    if (again != stack.end()) {
      std::vector<Index> loop(again, stack.end());
      if (loop.size() >= 3) out.push_back(std::move(loop));
      stack.erase(again + 1, stack.end());
    } else {
      stack.push_back(v);
    }
  }
  if (stack.size() >= 3) out.push_back(std::move(stack));
}

// Keeps the vertices still used, renumbered in order of first use.
void compact_vertices(Crust& crust) {
  std::vector<std::int64_t> renumber(crust.vertices.size(), -1);
  std::vector<Point> kept;
  for (Index& v : crust.faces.indices) {
    if (renumber[v] < 0) {
      renumber[v] = static_cast<std::int64_t>(kept.size());
      kept.push_back(crust.vertices[v]);
    }
    v = static_cast<Index>(renumber[v]);
  }
  crust.vertices = std::move(kept);
}

}  // namespace

void weld_short_edges(Crust& crust, double tolerance, CleanupCounts& counts) {
  UnionFind uf(crust.vertices.size());
  const double tol2 = tolerance * tolerance;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    const std::uint32_t n = crust.faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      const Index u = c[k], v = c[(k + 1) % n];
      if ((crust.vertices[u] - crust.vertices[v]).squaredNorm() <= tol2) uf.unite(u, v);
    }
  }
  for (Index v = 0; v < crust.vertices.size(); ++v) counts.vertices_welded += uf.find(v) != v;
  if (counts.vertices_welded == 0) return;

  Crust out;
  out.vertices = crust.vertices;
  std::vector<Index> corners;
  std::vector<std::vector<Index>> cycles;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    corners.clear();
    for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c) {
      const Index v = uf.find(*c);
      if (corners.empty() || corners.back() != v) corners.push_back(v);
    }
    while (corners.size() > 1 && corners.front() == corners.back()) corners.pop_back();
    cycles.clear();
    simple_cycles(corners, cycles);
    if (cycles.empty()) ++counts.faces_dropped;
    if (cycles.size() > 1) ++counts.faces_split;
    for (const auto& cycle : cycles) {
      out.faces.add(cycle.data(), cycle.data() + cycle.size());
      out.inner_pole.push_back(crust.inner_pole[f]);
      out.outer_pole.push_back(crust.outer_pole[f]);
    }
  }
  compact_vertices(out);
  crust = std::move(out);
}

void split_non_manifold_vertices(Crust& crust, CleanupCounts& counts) {
  // Corners of one vertex that are joined across a two-face edge belong to
  // the same fan.
  const Polygons& faces = crust.faces;
  struct Side {
    Index lo, hi, from, to;  // undirected edge and the corners at its ends
  };
  std::vector<Side> sides;
  sides.reserve(faces.indices.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::uint32_t o = faces.offsets[f], n = faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      const Index cu = o + k, cv = o + (k + 1) % n;
      const Index u = faces.indices[cu], v = faces.indices[cv];
      sides.push_back({std::min(u, v), std::max(u, v), u < v ? cu : cv, u < v ? cv : cu});
    }
  }
  std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
    return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
  });
  UnionFind fans(faces.indices.size());
  for (std::size_t i = 0; i + 1 < sides.size(); ++i)
    if (sides[i].lo == sides[i + 1].lo && sides[i].hi == sides[i + 1].hi) {
      fans.unite(sides[i].from, sides[i + 1].from);
      fans.unite(sides[i].to, sides[i + 1].to);
    }
  // The first fan met keeps the vertex; later fans get copies.
  std::vector<std::int64_t> owner(crust.vertices.size(), -1);
  std::vector<Index> copy_of_root(faces.indices.size(), 0);
  std::vector<std::uint8_t> root_done(faces.indices.size(), 0);
  for (Index c = 0; c < faces.indices.size(); ++c) {
    const Index root = fans.find(c), v = faces.indices[c];
    if (!root_done[root]) {
      root_done[root] = 1;
      if (owner[v] < 0) {
        owner[v] = root;
        copy_of_root[root] = v;
      } else {
        copy_of_root[root] = static_cast<Index>(crust.vertices.size());
        crust.vertices.push_back(crust.vertices[v]);
        ++counts.vertices_duplicated;
      }
    }
    crust.faces.indices[c] = copy_of_root[root];
  }
}

}  // namespace powercrust::internal
