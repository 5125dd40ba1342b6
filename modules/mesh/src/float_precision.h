// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <string>

#include "powercrust/mesh/poly_mesh.h"

namespace powercrust::mesh::internal {

// A one-line warning if rounding the mesh's coordinates to float moves a
// vertex by more than 1e-6 of the bounding-box diagonal (coordinates far
// from the origin relative to the model's size), else "".
std::string float_rounding_warning(const PolyMesh& mesh, const std::string& path);

}  // namespace powercrust::mesh::internal
