// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/power_diagram.h"

namespace powercrust::internal {

// §3.3: the power-diagram faces dual to regular-triangulation edges between
// an inner and an outer pole, as polygons of shared power vertices.
Crust extract_crust(const PowerDiagram& diagram, const std::vector<PoleLabel>& labels,
                    std::size_t& faces_dropped, const ProgressCallback& progress);

}  // namespace powercrust::internal
