// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Mesh files through OpenMesh's readers and writers, chosen by extension
// (case-insensitive):
//   .om   OpenMesh's own format: double coordinates and every persistent
//         property of any type (including Vec3d and the mesh-level
//         lone_edges); always binary.
//   .ply  polygons kept; float coordinates; scalar (int/double) vertex and
//         face properties as extra PLY properties, doubles written as
//         double (ascii: 17 digits), so they read back exactly. Vec3d and
//         mesh-level properties (lone_edges) are not written.
//   .off  .obj  polygons kept, float coordinates, no properties; text.
//   .stl  a triangulated copy (STL holds triangles only), float.
// Far from the origin for its size (the float step at its farthest
// coordinate above 5e-7 of its bounding-box diagonal, as in a georeferenced
// frame), a mesh whose coordinates are not all floats is written to .ply,
// .off and .obj with double coordinates instead ("property double x"; 17
// digits), and read back in double; .stl then refuses it.
#include <string>

#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh {

struct WriteOptions {
  bool binary = true;      // .ply and .stl: binary (true) or ascii
  bool properties = true;  // .om and .ply: write the mesh's properties
};

// Writes atomically (a temporary file in the target's folder, renamed onto
// the target when complete). If the format stores float coordinates and
// rounding moves a vertex by more than 1e-6 of the bounding-box diagonal,
// *warning (if given) receives a one-line explanation; otherwise it is
// cleared. Throws powercrust::Error("cannot write PATH: reason"), also for
// an unknown extension (the message lists the supported ones).
void write_mesh(const PolyMesh& mesh, const std::string& path, const WriteOptions& options = {},
                std::string* warning = nullptr);

// Checks before any work is done that write_mesh can write path: a known
// extension and an existing folder. Throws powercrust::Error otherwise.
void check_mesh_output(const std::string& path);

// Reads a mesh by extension, with the properties the format keeps (.om:
// all; .ply: the scalar ones) made persistent again. Vertex and face normals
// are recomputed. Throws powercrust::Error("cannot read PATH: reason").
PolyMesh read_mesh(const std::string& path);

}  // namespace powercrust::mesh
