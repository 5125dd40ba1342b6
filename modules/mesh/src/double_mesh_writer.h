// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// .ply, .obj and .off with double coordinates, for meshes that float would
// crush: OpenMesh 9's writers round every coordinate to float, and a scan
// in a georeferenced frame (millions of units from the origin) then loses
// its shape, and the solid its validity.
#include <string>

#include "mesh_formats.h"
#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh::internal {

// As OpenMesh writes the format, the coordinates in double: PLY with
// "property double x/y/z" and the same scalar properties (binary little
// endian or ascii), OBJ and OFF with 17 significant digits. `format` is
// Ply, Obj or Off.
void write_double_mesh(const PolyMesh& mesh, MeshFormat format, const std::string& path,
                       bool binary, bool properties);

}  // namespace powercrust::mesh::internal
