// SPDX-License-Identifier: GPL-3.0-or-later
#include "face_adder.h"

#include <algorithm>
#include <cstdint>

namespace powercrust::mesh::internal {
namespace {

// Per vertex, the faces using it, in ascending order (CSR).
struct VertexFaces {
  std::vector<std::uint32_t> offsets, faces;

  explicit VertexFaces(const Polygons& polygons) {
    std::uint32_t vertices = 0;
    for (Index v : polygons.indices) vertices = std::max(vertices, v + 1);
    offsets.assign(vertices + 1, 0);
    for (Index v : polygons.indices) ++offsets[v + 1];
    for (std::uint32_t v = 0; v < vertices; ++v) offsets[v + 1] += offsets[v];
    faces.resize(polygons.indices.size());
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t f = 0; f < polygons.size(); ++f)
      for (const Index* c = polygons.begin(f); c != polygons.end(f); ++c)
        faces[fill[*c]++] = static_cast<std::uint32_t>(f);
  }
};

bool has_edge(const Polygons& polygons, std::size_t f, Index a, Index b) {
  const Index* c = polygons.begin(f);
  const std::uint32_t n = polygons.degree(f);
  for (std::uint32_t k = 0; k < n; ++k) {
    const Index u = c[k], v = c[(k + 1) % n];
    if ((u == a && v == b) || (u == b && v == a)) return true;
  }
  return false;
}

}  // namespace

std::vector<std::size_t> breadth_first_order(const Polygons& faces) {
  // The faces across an edge (a, b) are those of a's faces that have the
  // edge: a vertex has a handful of faces, so this stays local in memory
  // (a sort of all edges and a binary search per edge took 0.12 s for 142k
  // crust polygons, this 0.02 s). Ascending face order, as that sort gave.
  const VertexFaces around(faces);
  std::vector<char> queued(faces.size(), 0);
  std::vector<std::size_t> order;  // doubles as the queue
  order.reserve(faces.size());
  for (std::size_t seed = 0; seed < faces.size(); ++seed) {
    if (queued[seed]) continue;
    queued[seed] = 1;
    order.push_back(seed);
    for (std::size_t head = order.size() - 1; head < order.size(); ++head) {
      const std::size_t f = order[head];
      const Index* c = faces.begin(f);
      const std::uint32_t n = faces.degree(f);
      for (std::uint32_t k = 0; k < n; ++k) {
        const Index a = c[k], b = c[(k + 1) % n];
        for (std::uint32_t i = around.offsets[a]; i < around.offsets[a + 1]; ++i) {
          const std::uint32_t g = around.faces[i];
          if (queued[g] || !has_edge(faces, g, a, b)) continue;
          queued[g] = 1;
          order.push_back(g);
        }
      }
    }
  }
  return order;
}

OpenMesh::FaceHandle FaceAdder::add(const Index* first, const Index* last) {
  corners_.clear();
  for (const Index* i = first; i != last; ++i) corners_.push_back(mesh_.vertex_handle(*i));
  if (corners_.size() < 3) return OpenMesh::FaceHandle();
  OpenMesh::FaceHandle fh = mesh_.add_face(corners_);
  if (!fh.is_valid() && may_flip_) {
    std::reverse(corners_.begin(), corners_.end());
    fh = mesh_.add_face(corners_);
  }
  if (!fh.is_valid()) {
    // Fresh corners always fit: the face becomes its own little patch.
    for (OpenMesh::VertexHandle& v : corners_) {
      // A copy, not a reference: add_vertex grows the point array first.
      const PolyMesh::Point point = mesh_.point(v);
      const OpenMesh::VertexHandle copy = mesh_.add_vertex(point);
      copies_.emplace_back(copy, v);
      v = copy;
    }
    fh = mesh_.add_face(corners_);
    ++report_.faces_failed;
    report_.vertices_duplicated += corners_.size();
  }
  if (fh.is_valid()) ++report_.faces;
  return fh;
}

}  // namespace powercrust::mesh::internal
