// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/power_diagram.h"

namespace powercrust::internal {

// §3.4: regular-triangulation triangles among inner poles, plus the edges
// between inner poles that lie in none of them.
PowerShape extract_power_shape(const PowerDiagram& diagram, const std::vector<PoleLabel>& labels,
                               const ProgressCallback& progress);

}  // namespace powercrust::internal
