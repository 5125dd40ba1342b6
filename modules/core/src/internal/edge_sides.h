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
// normals instead of turning gradually.
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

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

}  // namespace powercrust::internal
