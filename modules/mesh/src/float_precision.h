// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh::internal {

// A one-line warning if rounding the mesh's coordinates to float moves a
// vertex by more than 1e-6 of the bounding-box diagonal (coordinates far
// from the origin relative to the model's size), else "".
std::string float_rounding_warning(const PolyMesh& mesh, const std::string& path);

// Whether the float step at the mesh's farthest coordinate exceeds 5e-7 of
// its bounding-box diagonal.
bool float_step_too_coarse(const PolyMesh& mesh);

// Whether float coordinates would lose the mesh's shape: some coordinate is
// not a float, and the float step is too coarse (above). The core rounds a crust to float only where that
// step is at most 1e-6 of its diagonal (written_crust.h) and checks it as
// rounded; any crust it kept in double is caught here, with a margin for
// the two computations' rounding.
bool needs_double_coordinates(const PolyMesh& mesh);

}  // namespace powercrust::mesh::internal
