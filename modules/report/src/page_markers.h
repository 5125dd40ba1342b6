// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Where the run changed the solid, as point and line layers of the page.
#include <cstddef>
#include <string>
#include <vector>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/result.h"

namespace powercrust::report::internal {

struct MarkerLayer {
  std::string id, label, colour;
  std::size_t count = 0;         // markers of this kind in the run
  std::vector<float> positions;  // x y z each, at most the limit given
};

// One layer per kind of Result::repairs that occurred: the relabeled poles'
// centres (tunnels filled, bridges cut, components removed, voids filled).
std::vector<MarkerLayer> repair_markers(const Result& result, std::size_t limit_per_kind);

// The thinnest ball of each handle the solid keeps (Result::handles): one
// layer for the bridges, one for the tunnels, where any were located.
std::vector<MarkerLayer> handle_markers(const Result& result, std::size_t limit_per_kind);

// The crust's boundary edges (holes left open) as segment end points;
// `edges` receives their number.
std::vector<float> boundary_segments(const mesh::PolyMesh& crust, std::size_t& edges);

}  // namespace powercrust::report::internal
