// SPDX-License-Identifier: GPL-3.0-or-later
#include "face_adder.h"

#include <algorithm>
#include <cstdint>

namespace powercrust::mesh::internal {
namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}

}  // namespace

std::vector<std::size_t> breadth_first_order(const Polygons& faces) {
  // (edge, face) pairs sorted by edge: the faces sharing an edge are adjacent.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edges;
  edges.reserve(faces.indices.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const Index* c = faces.begin(f);
    const std::uint32_t n = faces.degree(f);
    for (std::uint32_t k = 0; k < n; ++k) {
      edges.emplace_back(edge_key(c[k], c[(k + 1) % n]), static_cast<std::uint32_t>(f));
    }
  }
  std::sort(edges.begin(), edges.end());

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
        const std::uint64_t key = edge_key(c[k], c[(k + 1) % n]);
        auto it = std::lower_bound(edges.begin(), edges.end(), std::make_pair(key, std::uint32_t{0}));
        for (; it != edges.end() && it->first == key; ++it) {
          if (queued[it->second]) continue;
          queued[it->second] = 1;
          order.push_back(it->second);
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
