// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Which of a sample's neighbours lie on its own side of a sharp edge, for
// the smoothing under Options::sharp_corners. A jet fitted across an edge
// is a rounded edge, and projecting onto it rounds the samples; fitted to
// the neighbours of one face only, it is that face. The sides are told
// apart by normals: estimated by principal components, then sharpened by
// bilateral filtering over the normals (each normal becomes the average of
// its neighbours' normals weighted by how close they already are, as in
// the bilateral normal step of Huang et al., "Edge-aware point set
// resampling", 2013), so that across an edge they part into the faces'
// normals instead of turning gradually. The two faces of a thin part have
// parallel normals; they are told apart by height along the normal.
#include <cmath>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

// Faces meeting at more than 30 degrees count as two sides; a smooth
// surface turns by less than that across a neighbourhood of 100 samples
// unless it is sampled far too sparsely for its curvature.
inline const double kSideCos = std::cos(30.0 * M_PI / 180.0);

// The unit normal, unoriented, of the least-squares plane through the first
// `count` entries of nearest (sample i and its neighbours, nearest first).
Point principal_normal(const std::vector<Point>& samples, const std::vector<Index>& nearest,
                       unsigned count);

// One bilateral pass: i's normal replaced by the mean of the normals of the
// first `count` entries of nearest, each turned to agree with i's and
// weighted by how close it already is. kSharpeningPasses of them part the
// normals at an edge.
Point bilateral_normal(const std::vector<Point>& normals, const std::vector<Index>& nearest,
                       unsigned count);
constexpr int kSharpeningPasses = 3;

// The entries j of `nearest` (of sample i, listed first) whose normal is
// within the sharp-edge angle of i's, either way round.
std::vector<Index> same_side(const std::vector<Index>& nearest, const std::vector<Point>& normals);

// The entries of `side` (sample i first) on i's own sheet: where their
// heights along i's normal part into groups by a gap wide against the
// groups' spread, the group holding i, split again while it parts (the two
// faces of a part a few spacings thick have parallel normals, so same_side
// keeps both). The entries keep their order, so i stays first.
std::vector<Index> same_sheet(const std::vector<Point>& samples, std::vector<Index> side,
                              const Point& normal);

// The entries of `side` (sample i first) whose oriented input normal
// (`oriented`, unit or zero for unknown) points within 90 degrees of i's:
// across a gap or a part too thin for same_sheet to part the two faces,
// the scans still saw them from opposite sides. Unknown normals are kept.
std::vector<Index> same_facing(std::vector<Index> side, const std::vector<Point>& oriented);

}  // namespace powercrust::internal
