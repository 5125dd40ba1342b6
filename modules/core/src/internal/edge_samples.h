// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Samples added on the sharp edges and corners of smoothed samples (after
// the last smoothing round, noise_smoothing.cpp). Random samples leave
// strips along an edge where the nearest sample stands a spacing or more
// from it, and there the crust cuts the edge off; the faces on either side
// still say where they meet. As in the edge-aware resampling of Huang et
// al. ("Edge-aware point set resampling", 2013), which inserts points up
// to the edges once the faces are denoised, each sample near an edge
// proposes the point where the planes of its neighbours' sides
// (edge_sides.h) meet: two at an edge, three at a corner; those half a
// spacing apart are kept.
#include <array>
#include <optional>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

// The point on the sharp edge or corner next to sample nearest[0] where
// the planes fitted to the sides of its neighbours meet, when there is
// one within two of its spacings.
// `normals`: the sharpened normals of edge_sides.h; `oriented`: as for
// same_facing, or empty.
struct EdgeProposal {
  Point point;
  bool corner = false;  // where three sides meet
  std::array<Point, 3> edges{};  // at a corner, the unit directions of its edges
};
// How the samples lie on their faces, which says how each face's plane is
// fitted. Smoothed: within the noise the smoothing left, and a fit trimmed
// once of the samples two RMS residuals off it. OnFaces (clean samples, as
// after outlier removal alone): exactly, and the fit is trimmed until no
// sample stands that far off, so that samples of another face that a side
// let in (next to a corner, where normals are estimated across two faces)
// all go; one trim left a clean cube's corner points 0.01 (a third of a
// spacing) off the corners.
enum class SampleNoise { Smoothed, OnFaces };
// Near: `nearest` are the smoothing's neighbours. The other two look
// again among kCornerNeighbours times as many, where the first look said
// so (`wider`):
//  - PastEdgeEnd: an edge was found that stops short of the point, as next
//    to a corner whose third face has too few samples among `nearest`;
//  - RoundedCorner: the faces found are not flat there, as around a corner
//    that the smoothing rounded, whose samples' sides mix the faces with
//    the rounding. The faces' planes are then trimmed as on clean faces,
//    the point may lie three spacings away, and only a corner (three
//    faces) is taken: an edge whose faces are not flat next to it is a
//    rounded part of a scan as often as an edge (Berger anchor took one
//    loop more with edges too).
// 20k cube, noise of 0.2% of the diagonal and 1% outliers, 6 seeds: the
// crust 0.84-1.31% of the diagonal from the true surface (worst at the
// corners) without the RoundedCorner look, 0.74-1.04% with it.
enum class Search { Near, PastEdgeEnd, RoundedCorner };
std::optional<EdgeProposal> edge_point(const std::vector<Point>& samples,
                                       const std::vector<Index>& nearest,
                                       const std::vector<Point>& normals,
                                       const std::vector<Point>& oriented,
                                       Search* wider = nullptr,
                                       SampleNoise noise = SampleNoise::Smoothed,
                                       Search search = Search::Near);
constexpr unsigned kCornerNeighbours = 3;

// q, where the smoothing moved sample nearest[0], moved onto the edge or
// corner when it lies beyond the plane of a side of its neighbours other
// than its own: past the edge. The planes here are taken across the
// sides' sharpened normals: under noise of about a spacing, planes fitted
// to a side's positions next to the edge turn towards the other face.
Point within_edges(const std::vector<Point>& samples, const std::vector<Index>& nearest,
                   const std::vector<Point>& normals, const std::vector<Point>& oriented,
                   const Point& q);

// The proposals (candidates[i], from sample i with neighbours nearest[i])
// that keep kSampleGap of a spacing from the samples and, corners first and
// then in the order of i, half a spacing from each other.
std::vector<Point> spaced_edge_points(const std::vector<Point>& samples,
                                      const std::vector<std::vector<Index>>& nearest,
                                      const std::vector<std::optional<EdgeProposal>>& candidates);

}  // namespace powercrust::internal
