// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The crust points farthest from a reference surface, for the report's
// "worst points" layer (ReportContent::worst_points).
#include <cstddef>
#include <vector>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/report/html_report.h"
#include "powercrust/result.h"

namespace powercrust::report {

// The `count` crust vertices farthest from the nearest vertex of the
// reference, farthest first. Distances are to the reference's vertices, not
// its faces: an overestimate by at most the reference's vertex spacing,
// which for a dense reference (a scanner's mesh) is below the crust's.
std::vector<WorstPoint> worst_points(const mesh::PolyMesh& crust,
                                     const std::vector<Point>& reference, std::size_t count = 50);

}  // namespace powercrust::report
