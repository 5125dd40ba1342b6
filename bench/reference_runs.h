// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the power crust is compared with, written as plainly as CGAL allows.
#include <string>

namespace powercrust::bench {

// CGAL's advancing-front surface reconstruction end to end: reads the text
// points with CGAL's reader, reconstructs, writes the triangles as PLY.
// Returns the seconds, or -1 when it fails.
double advancing_front_seconds(const std::string& xyz, const std::string& ply);

// CGAL's Delaunay triangulation of the points alone (range insertion, with
// its spatial sort); the reading is not timed.
double delaunay_seconds(const std::string& xyz);

}  // namespace powercrust::bench
