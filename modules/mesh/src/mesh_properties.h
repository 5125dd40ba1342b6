// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Creating the named properties of property_names.h, always persistent so
// that writers store them.
#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh::internal {

// For vertex, halfedge, edge and face property handles.
template <class Handle>
Handle add_persistent(PolyMesh& mesh, const char* name) {
  Handle h;
  mesh.add_property(h, name);
  mesh.property(h).set_persistent(true);
  return h;
}

template <class T>
OpenMesh::MPropHandleT<T> add_persistent_mesh_property(PolyMesh& mesh, const char* name) {
  OpenMesh::MPropHandleT<T> h;
  mesh.add_property(h, name);
  mesh.mproperty(h).set_persistent(true);
  return h;
}

inline OpenMesh::Vec3d to_vec3d(const Point& p) { return {p.x(), p.y(), p.z()}; }
inline Point to_point(const OpenMesh::Vec3d& p) { return {p[0], p[1], p[2]}; }

}  // namespace powercrust::mesh::internal
