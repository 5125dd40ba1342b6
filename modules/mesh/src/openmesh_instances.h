// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Like PropertyT<Vec3d> in poly_mesh.h: OpenMesh's importers also create
// texture-coordinate properties, whose push_back GCC warns about. Included
// by the files that read meshes.
#include <OpenMesh/Core/Geometry/VectorT.hh>
#include <OpenMesh/Core/Utils/Property.hh>

extern template class OpenMesh::PropertyT<OpenMesh::Vec2f>;
