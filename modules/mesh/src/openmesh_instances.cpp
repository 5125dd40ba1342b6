// SPDX-License-Identifier: GPL-3.0-or-later
// The one instantiation of OpenMesh property types whose push_back copies an
// uninitialised VectorT (OpenMesh's vectors do not initialise themselves).
// The copy is harmless (the slot is assigned before use), so GCC's warning
// is silenced here, before any header, and nowhere else.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include "openmesh_instances.h"
#include "powercrust/mesh/poly_mesh.h"

template class OpenMesh::PropertyT<OpenMesh::Vec3d>;
template class OpenMesh::PropertyT<OpenMesh::Vec2f>;
