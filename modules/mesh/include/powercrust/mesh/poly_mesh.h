// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The power crust and the power shape as OpenMesh meshes, with the
// algorithm's per-face and per-vertex data attached as named properties
// (names and types in property_names.h).
#include <array>
#include <cstddef>
#include <vector>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "powercrust/mesh/property_names.h"
#include "powercrust/result.h"

// OpenMesh's PropertyT<Vec3d>::push_back copies a default-constructed (so
// uninitialised) VectorT, which GCC's -Wmaybe-uninitialized reports in every
// file that creates a mesh. It is instantiated once instead, in the mesh
// library (src/openmesh_instances.cpp), where that warning is silenced.
extern template class OpenMesh::PropertyT<OpenMesh::Vec3d>;

namespace powercrust::mesh {

// Double precision throughout: power-diagram vertices of a dense sample are
// close together, and float would weld or flip them. Status lets callers
// delete and garbage-collect; normals are filled by the builders.
struct MeshTraits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
  EdgeAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<MeshTraits>;
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// What building a mesh had to do beyond copying.
struct BuildReport {
  std::size_t faces = 0;         // faces in the mesh
  // Faces OpenMesh's halfedge structure could not take as they were (a
  // complex edge or vertex); each was added on fresh copies of its vertices.
  std::size_t faces_failed = 0;
  std::size_t vertices_duplicated = 0;  // copies made for those faces
};

// The crust (Result::crust) as a polygon mesh, faces kept as the convex
// polygons they are. Vertex i is crust vertex i; duplicated vertices follow
// after the crust's. Properties: face inner_pole, outer_pole, inner_radius,
// outer_radius, inner_center, outer_center; vertex thickness, lfs.
PolyMesh crust_mesh(const Result& result, BuildReport* report = nullptr);

// The power shape (Result::power_shape, the approximate medial axis) as a
// triangle soup made a mesh: vertex i is power-shape vertex i (an inner pole
// centre, properties radius and pole), faces are its triangles. The medial
// axis is not a manifold: triangles are oriented to agree with their
// neighbours where possible, and those OpenMesh still refuses go onto
// duplicated vertices (counted in report). Power-shape edges in no triangle
// are returned in lone_edges (mesh vertex indices) and stored in the
// mesh-level property `lone_edges`.
PolyMesh medial_axis_mesh(const Result& result,
                          std::vector<std::array<Index, 2>>* lone_edges = nullptr,
                          BuildReport* report = nullptr);

}  // namespace powercrust::mesh
