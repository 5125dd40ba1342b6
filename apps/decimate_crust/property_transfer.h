// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Copying named OpenMesh properties between two meshes of different kinds
// (OpenMesh copies properties only within one mesh).
#include <vector>

#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::decimate::internal {

// For every persistent vertex (face) property of `from` whose value type is
// int, unsigned, float, double or Vec3d: adds a persistent property of the
// same name and type to `to` (or reuses it) and sets element i of `to` to
// element source[i] of `from`. source has one entry per element of `to`.
// Properties of other types are skipped: crust meshes have none.
template <class From, class To>
void transfer_vertex_properties(const From& from, To& to, const std::vector<int>& source);
template <class From, class To>
void transfer_face_properties(const From& from, To& to, const std::vector<int>& source);

}  // namespace powercrust::decimate::internal
