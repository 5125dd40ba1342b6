// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_set>

#include "internal/crust_cleanup.h"
#include "internal/parallel_blocks.h"
#include "internal/progress_ticker.h"
#include "internal/union_find.h"

namespace powercrust::internal {
namespace {

// The corners of one vertex that are joined across two-face edges form one
// fan; edges with more than two faces are non-manifold.
struct FanAnalysis {
  UnionFind corner_fans;
  std::vector<std::uint8_t> singular;  // per vertex: on a >2-face edge, or several fans
};

struct Side {
  Index lo, hi, at_lo, at_hi;  // undirected edge and the face's corners at its ends
};

// By (lo, hi): a counting sort by lo, then each vertex's few sides by hi
// (one std::sort of all sides took 0.3 s of a 95k-sample scan's run).
void sort_by_edge(std::vector<Side>& sides, std::size_t vertex_count) {
  std::vector<std::size_t> start(vertex_count + 1, 0);
  for (const Side& side : sides) ++start[side.lo + 1];
  for (std::size_t v = 0; v < vertex_count; ++v) start[v + 1] += start[v];
  std::vector<Side> sorted(sides.size());
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for (const Side& side : sides) sorted[fill[side.lo]++] = side;
  for (std::size_t v = 0; v < vertex_count; ++v)
    std::sort(sorted.begin() + std::ptrdiff_t(start[v]), sorted.begin() + std::ptrdiff_t(start[v + 1]),
              [](const Side& a, const Side& b) { return a.hi < b.hi; });
  sides.swap(sorted);
}

FanAnalysis analyze_fans(const Polygons& faces, std::size_t vertex_count) {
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
  sort_by_edge(sides, vertex_count);
  FanAnalysis fa{UnionFind(faces.indices.size()), std::vector<std::uint8_t>(vertex_count, 0)};
  for (std::size_t i = 0; i < sides.size();) {
    std::size_t j = i + 1;
    while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
    if (j - i > 2) fa.singular[sides[i].lo] = fa.singular[sides[i].hi] = 1;
    for (std::size_t k = i + 1; k < j; ++k) {
      fa.corner_fans.unite(sides[i].at_lo, sides[k].at_lo);
      fa.corner_fans.unite(sides[i].at_hi, sides[k].at_hi);
    }
    i = j;
  }
  std::vector<std::int64_t> first_fan(vertex_count, -1);
  for (Index c = 0; c < faces.indices.size(); ++c) {
    const Index v = faces.indices[c], fan = fa.corner_fans.find(c);
    if (first_fan[v] < 0) first_fan[v] = fan;
    else if (first_fan[v] != fan) fa.singular[v] = 1;
  }
  return fa;
}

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

// The crust with every vertex replaced by representative[vertex]; vertex
// indices stay those of the input (unused ones are removed later).
Crust relabel(const Crust& crust, const std::vector<Index>& representative,
              CleanupCounts& counts) {
  Crust out;
  out.vertices = crust.vertices;
  std::vector<Index> corners;
  std::vector<std::vector<Index>> cycles;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    corners.clear();
    for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c) {
      const Index v = representative[*c];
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
  return out;
}


std::vector<Index> short_edge_clusters(const Crust& crust, double tolerance) {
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
  std::vector<Index> cluster(crust.vertices.size());
  for (Index v = 0; v < cluster.size(); ++v) cluster[v] = uf.find(v);
  return cluster;
}

// A welded vertex sits at the centre of the vertices it replaces: moving
// them less than welding onto one of them would, so faces next to the
// cluster do not fold over their neighbours.
void move_to_cluster_centres(const std::vector<Point>& before,
                             const std::vector<Index>& representative, std::vector<Point>& after) {
  std::vector<Point> sum(before.size(), Point::Zero());
  std::vector<std::uint32_t> count(before.size(), 0);
  for (Index v = 0; v < before.size(); ++v) {
    sum[representative[v]] += before[v];
    ++count[representative[v]];
  }
  for (Index v = 0; v < before.size(); ++v)
    if (count[v] > 1) after[v] = sum[v] / count[v];
}

}  // namespace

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

// The unwelded crust is a manifold by construction. A cluster whose welding
// would make an edge or vertex singular is left unwelded, and the pass is
// repeated until none does (at worst nothing is welded).
void weld_short_edges(Crust& crust, double tolerance, CleanupCounts& counts) {
  const std::vector<Index> cluster = short_edge_clusters(crust, tolerance);
  std::vector<std::uint8_t> blocked(cluster.size(), 0);
  for (int round = 0; round < 64; ++round) {
    std::vector<Index> representative(cluster.size());
    for (Index v = 0; v < cluster.size(); ++v)
      representative[v] = blocked[cluster[v]] ? v : cluster[v];
    CleanupCounts attempt;
    Crust welded = relabel(crust, representative, attempt);
    const FanAnalysis fa = analyze_fans(welded.faces, welded.vertices.size());
    bool clean = true;
    for (Index v = 0; v < fa.singular.size(); ++v)
      if (fa.singular[v] && !blocked[cluster[v]] && cluster[v] == representative[v]) {
        blocked[cluster[v]] = 1;
        clean = false;
      }
    if (!clean) continue;
    move_to_cluster_centres(crust.vertices, representative, welded.vertices);
    for (Index v = 0; v < cluster.size(); ++v) attempt.vertices_welded += representative[v] != v;
    counts.vertices_welded += attempt.vertices_welded;
    counts.faces_dropped += attempt.faces_dropped;
    counts.faces_split += attempt.faces_split;
    compact_vertices(welded);
    crust = std::move(welded);
    return;
  }
}

void split_non_manifold_vertices(Crust& crust, CleanupCounts& counts) {
  FanAnalysis fa = analyze_fans(crust.faces, crust.vertices.size());
  // The first fan met keeps the vertex; later fans get copies.
  const std::size_t corners = crust.faces.indices.size();
  std::vector<std::int64_t> copy_of_fan(corners, -1);
  std::vector<std::uint8_t> vertex_taken(crust.vertices.size(), 0);
  for (Index c = 0; c < corners; ++c) {
    const Index fan = fa.corner_fans.find(c), v = crust.faces.indices[c];
    if (copy_of_fan[fan] < 0) {
      if (!vertex_taken[v]) {
        vertex_taken[v] = 1;
        copy_of_fan[fan] = v;
      } else {
        copy_of_fan[fan] = static_cast<std::int64_t>(crust.vertices.size());
        crust.vertices.push_back(crust.vertices[v]);
        ++counts.vertices_duplicated;
      }
    }
    crust.faces.indices[c] = static_cast<Index>(copy_of_fan[fan]);
  }
}

namespace {

using Cell = std::array<std::int64_t, 3>;

Cell cell_of(const Point& p, double side) {
  auto index = [side](double x) {
    return static_cast<std::int64_t>(std::clamp(std::floor(x / side), -4e18, 4e18));
  };
  return {index(p.x()), index(p.y()), index(p.z())};
}

// Vertices with another vertex at most gap away. Vertices sorted by cube
// of side gap; each looks in the 27 cubes around its own, as 9 runs of 3
// cubes consecutive in the sort (one search each, not 27), and stops at
// the first vertex found. (A sweep along one axis would be quadratic on a
// flat face perpendicular to it.)
std::vector<std::uint8_t> vertices_near_others(const std::vector<Point>& vertices, double gap,
                                               ProgressTicker& ticker) {
  std::vector<std::pair<Cell, Index>> sorted(vertices.size());
  for (Index v = 0; v < vertices.size(); ++v) sorted[v] = {cell_of(vertices[v], gap), v};
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint8_t> near(vertices.size(), 0);
  auto has_near = [&](const Cell& cell, Index v) {
    for (int d = 0; d < 9; ++d) {
      const Cell first{cell[0] + d % 3 - 1, cell[1] + d / 3 - 1, cell[2] - 1};
      auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(first, Index{0}));
      for (; it != sorted.end() && it->first[0] == first[0] && it->first[1] == first[1] &&
             it->first[2] <= cell[2] + 1;
           ++it)
        if (it->second != v && (vertices[it->second] - vertices[v]).squaredNorm() <= gap * gap)
          return true;
    }
    return false;
  };
  parallel_blocks(sorted.size(), ticker, [&](std::size_t i) {
    near[sorted[i].second] = has_near(sorted[i].first, sorted[i].second);
  });
  return near;
}

}  // namespace

void separate_touching_vertices(Crust& crust, double gap, CleanupCounts& counts,
                                const ProgressCallback& progress) {
  if (!(gap > 0)) return;
  ProgressTicker ticker(progress, Phase::Crust, 0.9, 0.99, crust.vertices.size(), kLoopStride);
  const std::vector<std::uint8_t> near = vertices_near_others(crust.vertices, gap, ticker);
  std::vector<Point> neighbour_sum(crust.vertices.size(), Point::Zero());
  std::vector<std::uint32_t> neighbours(crust.vertices.size(), 0);
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    const std::uint32_t n = crust.faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      if (!near[c[k]]) continue;
      neighbour_sum[c[k]] += crust.vertices[c[(k + 1) % n]] + crust.vertices[c[(k + n - 1) % n]];
      neighbours[c[k]] += 2;
    }
  }
  for (Index v = 0; v < crust.vertices.size(); ++v) {
    if (!near[v] || neighbours[v] == 0) continue;
    const Point towards = neighbour_sum[v] / neighbours[v] - crust.vertices[v];
    const double length = towards.norm();
    if (!(length > 0)) continue;
    crust.vertices[v] += towards * (std::min(gap, 0.1 * length) / length);
    ++counts.vertices_separated;
  }
}

namespace {

// Per vertex, the face and the two neighbours of each of its first two
// corners; count is the number of corners.
struct TwoCorners {
  std::uint32_t count = 0;
  std::array<std::uint32_t, 2> face{};
  std::array<std::array<Index, 2>, 2> around{};
};

std::uint64_t edge_key(Index a, Index b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}

std::vector<TwoCorners> two_corner_vertices(const Crust& crust, ProgressTicker& ticker) {
  std::vector<TwoCorners> tc(crust.vertices.size());
  for (std::uint32_t f = 0; f < crust.faces.size(); ++f) {
    ticker.step();
    const Index* c = crust.faces.begin(f);
    const std::uint32_t n = crust.faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      TwoCorners& t = tc[c[k]];
      if (t.count < 2) {
        t.face[t.count] = f;
        t.around[t.count] = {std::min(c[(k + n - 1) % n], c[(k + 1) % n]),
                             std::max(c[(k + n - 1) % n], c[(k + 1) % n])};
      }
      ++t.count;
    }
  }
  return tc;
}

// The crust's edges, looked up through the faces around a vertex (with
// the vertex counts of two_corner_vertices as their sizes), and the edges
// a dissolving adds. A hash set of all edges took most of this step (1M
// ellipsoid: 3 million inserts).
class CrustEdges {
 public:
  CrustEdges(const Crust& crust, const std::vector<TwoCorners>& tc) : crust_(crust) {
    offsets_.assign(tc.size() + 1, 0);
    for (std::size_t v = 0; v < tc.size(); ++v) offsets_[v + 1] = offsets_[v] + tc[v].count;
    faces_.resize(offsets_.back());
    std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
    for (std::uint32_t f = 0; f < crust.faces.size(); ++f)
      for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c) faces_[fill[*c]++] = f;
  }
  bool contains(Index a, Index b) const {
    if (added_.count(edge_key(a, b))) return true;
    for (std::size_t k = offsets_[a]; k < offsets_[a + 1]; ++k) {
      const Index* c = crust_.faces.begin(faces_[k]);
      const std::uint32_t n = crust_.faces.degree(faces_[k]);
      for (std::uint32_t i = 0; i < n; ++i)
        if (c[i] == a && (c[(i + 1) % n] == b || c[(i + n - 1) % n] == b)) return true;
    }
    return false;
  }
  void add(Index a, Index b) { added_.insert(edge_key(a, b)); }

 private:
  const Crust& crust_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> faces_;
  std::unordered_set<std::uint64_t> added_;
};

}  // namespace

void dissolve_two_face_vertices(Crust& crust, CleanupCounts& counts,
                                const ProgressCallback& progress) {
  ProgressTicker ticker(progress, Phase::Crust, 0.7, 0.79, crust.faces.size(), kLoopStride);
  const std::vector<TwoCorners> tc = two_corner_vertices(crust, ticker);
  CrustEdges edges(crust, tc);
  std::vector<std::uint32_t> degree(crust.faces.size());
  for (std::uint32_t f = 0; f < crust.faces.size(); ++f) degree[f] = crust.faces.degree(f);
  std::vector<std::uint8_t> dissolve(crust.vertices.size(), 0);
  for (Index v = 0; v < tc.size(); ++v) {
    const TwoCorners& t = tc[v];
    if (t.count != 2 || t.face[0] == t.face[1] || t.around[0] != t.around[1]) continue;
    const Index a = t.around[0][0], b = t.around[0][1];
    if (dissolve[a] || dissolve[b] || edges.contains(a, b)) continue;
    if (degree[t.face[0]] <= 3 || degree[t.face[1]] <= 3) continue;
    dissolve[v] = 1;
    --degree[t.face[0]], --degree[t.face[1]];
    edges.add(a, b);
    ++counts.vertices_dissolved;
  }
  if (counts.vertices_dissolved == 0) return;
  Polygons kept;
  std::vector<Index> corners;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    corners.clear();
    for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c)
      if (!dissolve[*c]) corners.push_back(*c);
    kept.add(corners.data(), corners.data() + corners.size());
  }
  crust.faces = std::move(kept);
  compact_vertices(crust);
}

}  // namespace powercrust::internal
