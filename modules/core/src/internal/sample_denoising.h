// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Cleaning noisy scans before the Delaunay triangulation (Options::outlier_factor,
// Options::smoothing_neighbors). §6.1's skinnyness test removes the poles that
// noise of about the sample spacing creates; noise larger than that leaves
// samples whose cells are not skinny at all, and only moving the samples helps.
#include <cstdint>
#include <functional>
#include <vector>

#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// flags[i] = 1 when sample i is an outlier: the RMS distance to its nearest
// samples exceeds factor times the samples' average spacing. fraction()
// reports progress (from CGAL's thread, see stoppable_callback.h).
std::vector<std::uint8_t> find_outlier_samples(const std::vector<Point>& samples, double factor,
                                               const std::function<void(double)>& fraction);

// Moves every sample onto the degree-2 jet surface fitted to its
// `neighbors` nearest samples, `rounds` times. fraction() reports progress.
// Returns the mean distance a sample moved.
double smooth_samples(std::vector<Point>& samples, unsigned neighbors, unsigned rounds,
                    const std::function<void(double)>& fraction);

}  // namespace powercrust::internal
