// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/mesh/surface_report.h"

namespace powercrust::mesh {

SurfaceTopology check_mesh(const PolyMesh& mesh) {
  Polygons faces;
  faces.indices.reserve(mesh.n_halfedges() / 2);
  std::vector<std::uint32_t> corners;
  for (const OpenMesh::FaceHandle f : mesh.faces()) {  // skips deleted faces
    corners.clear();
    for (const OpenMesh::VertexHandle v : mesh.fv_range(f)) {
      corners.push_back(static_cast<std::uint32_t>(v.idx()));
    }
    faces.add(corners.data(), corners.data() + corners.size());
  }
  return check_surface(faces, mesh.n_vertices());
}

}  // namespace powercrust::mesh
