// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// Where scans overlap, their union samples the surface twice or more as
// densely as one scan, with the copies a fraction of the spacing apart -
// noise the power crust would turn into tiny bumps and slivers. A voxel
// grid with a leaf about the sample spacing keeps one point (the centroid)
// per cell: single-coverage regions are nearly untouched, overlaps come out
// at single-scan density, and the averaging cancels small misalignment.
//
// Cells are hashed, not allocated: any extent and leaf works.
std::vector<Point> voxel_merge(const std::vector<Point>& points, double leaf);

// The same cells, with each cell's normal: the mean of its points' unit
// normals (one per point; zero = unknown), zero where they are unknown or
// disagree (the mean shorter than 1/2: a thin part seen from both sides).
struct OrientedPoints {
  std::vector<Point> points;
  std::vector<Point> normals;
};
OrientedPoints voxel_merge(const std::vector<Point>& points, const std::vector<Point>& normals,
                           double leaf);

// The median distance from a point to its nearest other point, over an even
// subset of `samples` points: how densely `points` sample the surface.
double median_spacing(const std::vector<Point>& points, std::size_t samples = 5000);

}  // namespace powercrust::scan
