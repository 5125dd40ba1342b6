// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// OpenMesh 9's .ply, .obj and .off readers parse coordinates as float; a
// mesh far from the origin for its size (a georeferenced scan, or what
// double_mesh_writer.h wrote) comes back crushed. Where that is the case,
// its vertices' coordinates are read again from the file in double.
#include <string>

#include "mesh_formats.h"
#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh::internal {

// If the float step at the mesh's farthest coordinate exceeds 5e-7 of its
// bounding-box diagonal, overwrites the coordinates of its first vertices
// (in file order, as OpenMesh's readers add them) with the file's, parsed
// in double. Files whose vertex list cannot be matched to the mesh's are
// left as OpenMesh read them.
void reread_double_coordinates(PolyMesh& mesh, MeshFormat format, const std::string& path);

}  // namespace powercrust::mesh::internal
