// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/surface_check.h"

namespace powercrust::mesh {

// powercrust::check_surface on the mesh's (non-deleted) faces, counted over
// all of the mesh's vertex indices: the same combinatorial checks the core
// applies to Result::crust, now on what a file or a mesh edit produced.
SurfaceTopology check_mesh(const PolyMesh& mesh);

}  // namespace powercrust::mesh
