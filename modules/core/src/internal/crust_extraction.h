// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <vector>

#include "internal/power_diagram.h"

namespace powercrust::internal {

// §3.3: the power-diagram faces dual to regular-triangulation edges between
// an inner and an outer pole, as polygons of shared power vertices.
// omit(inner, outer), when given, leaves out the face of that pole pair
// (§7.1 intentional holes); those faces are counted in faces_omitted.
using FaceFilter = std::function<bool(std::int32_t inner, std::int32_t outer)>;
Crust extract_crust(const PowerDiagram& diagram, const std::vector<PoleLabel>& labels,
                    const FaceFilter& omit, std::size_t& faces_dropped,
                    std::size_t& faces_omitted, const ProgressCallback& progress);

}  // namespace powercrust::internal
