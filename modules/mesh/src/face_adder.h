// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Adding polygons to an OpenMesh halfedge mesh when some of them do not fit
// its manifold structure.
#include <cstddef>
#include <utility>
#include <vector>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/polygons.h"

namespace powercrust::mesh::internal {

// The faces in breadth-first order over shared edges, one component after
// another. Added in this order, every face but a component's first touches
// faces already in the mesh along an edge, so OpenMesh never has to join
// separately grown patches at a vertex (which it may refuse).
std::vector<std::size_t> breadth_first_order(const Polygons& faces);

class FaceAdder {
 public:
  // may_flip: the faces have no meaningful orientation (the medial axis),
  // so a face refused one way is tried reversed before duplicating.
  FaceAdder(PolyMesh& mesh, bool may_flip) : mesh_(mesh), may_flip_(may_flip) {}

  // Adds the polygon of mesh vertex indices [first, last). If OpenMesh
  // refuses it, it goes onto fresh copies of its vertices. Returns an
  // invalid handle only for a polygon of fewer than three corners.
  OpenMesh::FaceHandle add(const Index* first, const Index* last);

  const BuildReport& report() const { return report_; }
  // (copy, original) for every duplicated vertex, in creation order.
  const std::vector<std::pair<OpenMesh::VertexHandle, OpenMesh::VertexHandle>>& copies() const {
    return copies_;
  }

 private:
  PolyMesh& mesh_;
  bool may_flip_;
  BuildReport report_;
  std::vector<OpenMesh::VertexHandle> corners_;
  std::vector<std::pair<OpenMesh::VertexHandle, OpenMesh::VertexHandle>> copies_;
};

}  // namespace powercrust::mesh::internal
