// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Normals of a range scan from its scanner's pixel grid (Stanford PLY
// `range_grid`). The neighbours of a sample are the samples of the pixels
// around it, not the nearest points in space: a fit then never reaches
// across a depth jump to another part of the object (an ear seen in front of
// the head), and no k-d tree is needed.
#include <cstdint>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

struct RangeGrid {
  int width = 0, height = 0;
  // Row-major, width * height cells, each an index into the points or -1.
  std::vector<std::int32_t> cells;
};

// Where the scanner is in a range scan's own frame. The Stanford range
// images (Cyberware PLYs with range_grid) look down the -z axis from far up
// +z (measured on the bunny's 10 scans: 97-98% of the true outward normals
// at their points have n_z > 0). PCL's organised clouds are in the
// camera's frame, the camera at the origin.
enum class ScannerAt { FarAlongPlusZ, Origin };

// One unit normal per point, facing the scanner: the least-squares plane
// (PCA) of the samples in the (2 radius + 1)^2 pixels around its own that
// lie within 4x the scan's median distance between adjacent pixels'
// samples.
// A point with fewer than 4 such samples, or in no cell, gets the zero
// vector: its normal is left to a fit in space (ScanSurface). Throws
// powercrust::Error when the grid does not fit the points.
std::vector<Eigen::Vector3d> range_grid_normals(
    const std::vector<Point>& points, const RangeGrid& grid, int radius = 2,
    ScannerAt scanner = ScannerAt::FarAlongPlusZ);

}  // namespace powercrust::scan
