// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/crust_region.h"

#include <algorithm>
#include <unordered_map>

#include "internal/crust_cleanup.h"

namespace powercrust::internal {
namespace {

// The polygons around each vertex: polygons of vertex v are
// polygon[first[v]] .. polygon[first[v + 1] - 1].
struct VertexPolygons {
  std::vector<std::uint32_t> first, polygon;
  explicit VertexPolygons(const Crust& crust) : first(crust.vertices.size() + 1, 0) {
    for (Index v : crust.faces.indices) ++first[v + 1];
    for (std::size_t v = 0; v < crust.vertices.size(); ++v) first[v + 1] += first[v];
    polygon.resize(crust.faces.indices.size());
    std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
    for (std::size_t f = 0; f < crust.faces.size(); ++f)
      for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c)
        polygon[next[*c]++] = std::uint32_t(f);
  }
};

std::uint64_t edge_key(Index a, Index b) { return std::uint64_t(a) << 32 | b; }

constexpr Index kNoVertex = ~Index(0);

// Polygon f has the edge from a to b.
bool has_edge(const Polygons& faces, std::uint32_t f, Index a, Index b) {
  for (std::uint32_t k = 0, n = faces.degree(f); k < n; ++k)
    if (faces.begin(f)[k] == a && faces.begin(f)[(k + 1) % n] == b) return true;
  return false;
}

// The edges with no polygon on their other side (looked up through the
// polygons around their end: a hash of all edges took 2 s on the whole
// Happy Buddha).
std::vector<std::array<Index, 2>> border_edges(const Crust& part) {
  const VertexPolygons around(part);
  const Polygons& faces = part.faces;
  std::vector<std::array<Index, 2>> border;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::uint32_t k = 0, n = faces.degree(f); k < n; ++k) {
      const Index a = faces.begin(f)[k], b = faces.begin(f)[(k + 1) % n];
      bool paired = false;
      for (std::uint32_t i = around.first[b]; i < around.first[b + 1] && !paired; ++i)
        paired = has_edge(faces, around.polygon[i], b, a);
      if (!paired) border.push_back({a, b});
    }
  std::sort(border.begin(), border.end());
  border.erase(std::unique(border.begin(), border.end()), border.end());
  return border;
}

}  // namespace

CrustRegion cut_region(const Crust& crust, const std::vector<std::int64_t>& seeds, int rings) {
  CrustRegion region;
  region.in_region.assign(crust.faces.size(), 0);
  const VertexPolygons around(crust);
  std::vector<std::uint32_t> front;
  for (std::int64_t s : seeds)
    if (!region.in_region[s]) region.in_region[s] = 1, front.push_back(std::uint32_t(s));
  for (int r = 0; r < rings && !front.empty(); ++r) {
    std::vector<std::uint32_t> next;
    for (std::uint32_t f : front)
      for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c)
        for (std::uint32_t k = around.first[*c]; k < around.first[*c + 1]; ++k)
          if (!region.in_region[around.polygon[k]]) region.in_region[around.polygon[k]] = 1, next.push_back(around.polygon[k]);
    front = std::move(next);
  }
  std::vector<Index> part_vertex(crust.vertices.size(), kNoVertex);
  std::vector<Index> corners;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    if (!region.in_region[f]) continue;
    corners.clear();
    for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c) {
      Index& at = part_vertex[*c];
      if (at == kNoVertex)
        at = Index(region.crust_vertex.size()), region.crust_vertex.push_back(*c),
        region.part.vertices.push_back(crust.vertices[*c]);
      corners.push_back(at);
    }
    region.part.faces.add(corners.data(), corners.data() + corners.size());
    region.part.inner_pole.push_back(crust.inner_pole[f]);
    region.part.outer_pole.push_back(crust.outer_pole[f]);
  }
  region.border = border_edges(region.part);
  return region;
}

bool border_kept(const CrustRegion& region, const Crust& worked, const std::vector<Point>& written) {
  std::unordered_map<std::uint64_t, int> uses;
  for (const auto& [a, b] : region.border) uses[edge_key(a, b)] = 0;
  const Polygons& faces = worked.faces;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (std::uint32_t k = 0, n = faces.degree(f); k < n; ++k) {
      const auto it = uses.find(edge_key(faces.begin(f)[k], faces.begin(f)[(k + 1) % n]));
      if (it != uses.end()) ++it->second;
    }
  for (const auto& [a, b] : region.border) {
    if (uses[edge_key(a, b)] != 1) return false;
    for (Index v : {a, b})
      if (v >= worked.vertices.size() || worked.vertices[v] != written[v]) return false;
  }
  return true;
}

Crust put_back(const Crust& crust, const CrustRegion& region, const Crust& worked) {
  Crust out;
  out.vertices = crust.vertices;
  std::vector<Index> to_crust(worked.vertices.size());
  for (std::size_t v = 0; v < worked.vertices.size(); ++v) {
    if (v < region.crust_vertex.size()) {
      to_crust[v] = region.crust_vertex[v];
      out.vertices[to_crust[v]] = worked.vertices[v];
    } else {
      to_crust[v] = Index(out.vertices.size());
      out.vertices.push_back(worked.vertices[v]);
    }
  }
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    if (region.in_region[f]) continue;
    out.faces.add(crust.faces.begin(f), crust.faces.end(f));
    out.inner_pole.push_back(crust.inner_pole[f]);
    out.outer_pole.push_back(crust.outer_pole[f]);
  }
  std::vector<Index> corners;
  for (std::size_t f = 0; f < worked.faces.size(); ++f) {
    corners.clear();
    for (const Index* c = worked.faces.begin(f); c != worked.faces.end(f); ++c) corners.push_back(to_crust[*c]);
    out.faces.add(corners.data(), corners.data() + corners.size());
    out.inner_pole.push_back(worked.inner_pole[f]);
    out.outer_pole.push_back(worked.outer_pole[f]);
  }
  compact_vertices(out);
  return out;
}

}  // namespace powercrust::internal
