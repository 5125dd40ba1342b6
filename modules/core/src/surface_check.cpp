// SPDX-License-Identifier: GPL-3.0-or-later
// Combinatorial checks of a polygon surface: closed (every edge has two
// faces), manifold (and every vertex a single fan of faces), consistently
// oriented (the two faces of an edge traverse it in opposite directions),
// and its Euler characteristic and components for the genus.
#include <algorithm>
#include <array>

#include "internal/union_find.h"
#include "powercrust/error.h"
#include "powercrust/surface_check.h"

namespace powercrust {
namespace {

using internal::UnionFind;

// A directed side of a face: from the vertex at corner `from` to the one at
// the next corner of its face. 16 bytes: the check runs beside the mesh
// building, whose peak memory it adds to.
struct HalfEdge {
  std::uint32_t lo, hi;  // the undirected edge
  std::uint32_t from;
  std::uint32_t face : 31;
  std::uint32_t forward : 1;  // traversed lo -> hi
};

std::uint32_t next_corner(const Polygons& faces, std::uint32_t face, std::uint32_t corner) {
  const std::uint32_t o = faces.offsets[face];
  return o + (corner - o + 1) % faces.degree(face);
}

std::vector<HalfEdge> half_edges(const Polygons& faces, SurfaceTopology& t) {
  std::vector<HalfEdge> h;
  h.reserve(faces.indices.size());
  for (std::uint32_t f = 0; f < faces.size(); ++f) {
    const std::uint32_t n = faces.degree(f), o = faces.offsets[f];
    std::vector<std::uint32_t> distinct(faces.begin(f), faces.end(f));
    std::sort(distinct.begin(), distinct.end());
    if (std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 3) ++t.degenerate_faces;
    for (std::uint32_t k = 0; k < n; ++k) {
      const std::uint32_t cu = o + k, cv = o + (k + 1) % n;
      const std::uint32_t u = faces.indices[cu], v = faces.indices[cv];
      h.push_back({std::min(u, v), std::max(u, v), cu, f, u < v});
    }
  }
  std::sort(h.begin(), h.end(), [](const HalfEdge& a, const HalfEdge& b) {
    return a.lo != b.lo ? a.lo < b.lo : a.hi < b.hi;
  });
  return h;
}

// Joins the corners at each end of a two-face edge, so that afterwards the
// corners of one vertex fall into one class per fan.
void classify_edges(const Polygons& polys, const std::vector<HalfEdge>& h, SurfaceTopology& t,
                    UnionFind& corners, UnionFind& faces) {
  for (std::size_t i = 0; i < h.size();) {
    std::size_t j = i;
    while (j < h.size() && h[j].lo == h[i].lo && h[j].hi == h[i].hi) {
      if (j > i) faces.unite(h[i].face, h[j].face);
      ++j;
    }
    ++t.edges;
    const std::size_t count = j - i;
    if (count == 1) ++t.boundary_edges;
    if (count > 2) ++t.non_manifold_edges;
    if (count == 2) {
      const HalfEdge &a = h[i], &b = h[i + 1];
      if (a.forward == b.forward) ++t.misoriented_edges;
      const bool same = a.forward == b.forward;
      const std::uint32_t a_to = next_corner(polys, a.face, a.from), b_to = next_corner(polys, b.face, b.from);
      corners.unite(a.from, same ? b.from : b_to);
      corners.unite(a_to, same ? b_to : b.from);
    }
    i = j;
  }
}

}  // namespace

SurfaceTopology check_surface(const Polygons& polys, std::size_t vertex_count) {
  if (polys.size() >> 31) throw Error("check_surface: more than 2^31 faces");  // HalfEdge::face
  SurfaceTopology t;
  t.faces = polys.size();
  UnionFind corners(polys.indices.size()), faces(polys.size());
  classify_edges(polys, half_edges(polys, t), t, corners, faces);  // the half-edges go before the fans

  // Fans per vertex: count distinct corner classes among a vertex's corners.
  std::vector<std::array<std::uint32_t, 2>> vertex_class;
  vertex_class.reserve(polys.indices.size());
  for (std::uint32_t c = 0; c < polys.indices.size(); ++c)
    vertex_class.push_back({polys.indices[c], corners.find(c)});
  std::sort(vertex_class.begin(), vertex_class.end());
  vertex_class.erase(std::unique(vertex_class.begin(), vertex_class.end()), vertex_class.end());
  std::vector<std::uint32_t> fans(vertex_count, 0);
  for (const auto& vc : vertex_class) ++fans[vc[0]];
  for (std::uint32_t f : fans) {
    t.vertices += f > 0;
    t.non_manifold_vertices += f > 1;
  }
  for (std::uint32_t f = 0; f < polys.size(); ++f) t.components += faces.find(f) == f;
  t.euler_characteristic = long(t.vertices) - long(t.edges) + long(t.faces);
  return t;
}

}  // namespace powercrust
