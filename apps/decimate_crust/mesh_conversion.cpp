// SPDX-License-Identifier: GPL-3.0-or-later
// PolyMesh -> TriMesh by fans, TriMesh -> PolyMesh, properties kept.
#include <string>
#include <vector>

#include "crust_decimation.h"
#include "powercrust/error.h"
#include "property_transfer.h"

namespace powercrust::decimate {
namespace {

using VH = OpenMesh::VertexHandle;

// A fan from corner `start` adds the diagonals start-k. None may already be
// an edge of the polygon mesh or of the triangles so far: that edge would
// then have more than two faces, which the halfedge structure refuses.
bool fan_is_free(const mesh::PolyMesh& polygons, const mesh::TriMesh& triangles,
                 const std::vector<VH>& corners, std::size_t start) {
  const std::size_t n = corners.size();
  for (std::size_t k = 2; k + 1 < n; ++k) {
    const VH a = corners[start], b = corners[(start + k) % n];
    if (polygons.find_halfedge(a, b).is_valid() || triangles.find_halfedge(a, b).is_valid())
      return false;
  }
  return true;
}

// Adds the face's triangles; returns how many (0: no fan fits).
std::size_t add_fan(const mesh::PolyMesh& polygons, mesh::TriMesh& triangles,
                    const std::vector<VH>& corners) {
  const std::size_t n = corners.size();
  for (std::size_t start = 0; start < n; ++start) {
    if (!fan_is_free(polygons, triangles, corners, start)) continue;
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const VH a = corners[start], b = corners[(start + k) % n], c = corners[(start + k + 1) % n];
      if (!triangles.add_face(a, b, c).is_valid()) return 0;
    }
    return n - 2;
  }
  return 0;
}

}  // namespace

// Vertex i of a polygon mesh without deleted vertices (as read from a file)
// is vertex i of the triangles, so that fan_is_free can look corners up in
// both meshes; deleted vertices are kept, isolated, for the same reason.
mesh::TriMesh triangulate(const mesh::PolyMesh& polygons) {
  mesh::TriMesh triangles;
  std::vector<int> vertex_source, face_source;
  std::vector<VH> index(polygons.n_vertices());
  for (const VH v : polygons.all_vertices()) {
    index[v.idx()] = triangles.add_vertex(polygons.point(v));
    vertex_source.push_back(v.idx());
  }
  std::vector<VH> corners;
  for (const OpenMesh::FaceHandle f : polygons.faces()) {
    corners.clear();
    for (const VH v : polygons.fv_range(f)) corners.push_back(index[v.idx()]);
    const std::size_t added = add_fan(polygons, triangles, corners);
    if (added == 0)
      throw Error("face " + std::to_string(f.idx()) + " cannot be split into triangles "
                  "without doubling an edge");
    face_source.insert(face_source.end(), added, f.idx());
  }
  internal::transfer_vertex_properties(polygons, triangles, vertex_source);
  internal::transfer_face_properties(polygons, triangles, face_source);
  triangles.update_normals();
  return triangles;
}

mesh::PolyMesh to_poly_mesh(const mesh::TriMesh& triangles) {
  mesh::PolyMesh polygons;
  std::vector<int> vertex_source, face_source;
  std::vector<VH> index(triangles.n_vertices());
  for (const VH v : triangles.vertices()) {  // skips deleted vertices
    index[v.idx()] = polygons.add_vertex(triangles.point(v));
    vertex_source.push_back(v.idx());
  }
  std::vector<VH> corners;
  for (const OpenMesh::FaceHandle f : triangles.faces()) {
    corners.clear();
    for (const VH v : triangles.fv_range(f)) corners.push_back(index[v.idx()]);
    if (!polygons.add_face(corners).is_valid())
      throw Error("triangle " + std::to_string(f.idx()) + " does not fit a manifold mesh");
    face_source.push_back(f.idx());
  }
  internal::transfer_vertex_properties(triangles, polygons, vertex_source);
  internal::transfer_face_properties(triangles, polygons, face_source);
  polygons.update_normals();
  return polygons;
}

}  // namespace powercrust::decimate
