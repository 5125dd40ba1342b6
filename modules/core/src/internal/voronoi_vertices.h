// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Delaunay triangulation's finite cells copied into flat arrays, with
// the samples renumbered in the triangulation's spatial (insertion) order:
// the per-sample passes of pole_choice then read nearby memory for nearby
// samples, on any number of threads.
#include <array>
#include <cstdint>
#include <vector>

#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

constexpr std::int32_t kCorner = -1;  // a box corner as a cell's vertex

// The samples in spatial order: rank r is sample sample_of_rank[r].
struct SpatialSamples {
  std::vector<std::int32_t> sample_of_rank;
  std::vector<Point> positions;  // by rank
};

// The finite cells in CGAL's order: where two cells are equally far from a
// sample, its pole is the first, as in a pass over CGAL's cells.
struct VoronoiVertices {
  std::vector<Point> centers;                      // circumcentres
  std::vector<std::array<std::int32_t, 4>> ranks;  // vertices in CGAL's order (kCorner = box)

  std::size_t size() const { return centers.size(); }
  // Whether a vertex of cell c is a box corner.
  bool touches_box(std::size_t c) const {
    const auto& r = ranks[c];
    return r[0] == kCorner || r[1] == kCorner || r[2] == kCorner || r[3] == kCorner;
  }
};

// Per sample (by sample index, not rank).
struct SamplePoles {
  std::vector<std::array<std::int32_t, 2>> chosen;  // the cells of its two poles
  std::vector<std::array<std::int32_t, 2>> cells;   // the same after the noise test
  std::vector<double> spacing;                      // distance to its nearest sample
};

// §5.1 and §6.1 per sample: its poles (farthest Voronoi vertex, farthest on
// the other side), the skinnyness test when options.noise_lambda > 0, and
// its nearest-sample distance. Under the skinnyness test, the second pole
// of a `constructed` sample (an added edge point, by sample index; empty:
// none) lies on its neighbours' side (pole_choice.cpp).
// Runs on the worker threads; the result does not depend on their number.
// Reports Phase::Poles from 0.45 to 0.8.
SamplePoles choose_sample_poles(const SpatialSamples& samples, const VoronoiVertices& vv,
                                const Options& options,
                                const std::vector<std::uint8_t>& constructed,
                                const ProgressCallback& progress);

}  // namespace powercrust::internal
