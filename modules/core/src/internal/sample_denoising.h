// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Cleaning noisy scans before the Delaunay triangulation (Options::outlier_factor,
// Options::smoothing_neighbors). §6.1's skinnyness test removes the poles that
// noise of about the sample spacing creates; noise larger than that leaves
// samples whose cells are not skinny at all, and only moving the samples helps.
#include <cstdint>
#include <functional>
#include <vector>

#include "internal/nearest_samples.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// flags[i] = 1 when sample i is an outlier: the RMS distance to its nearest
// samples exceeds factor times the samples' average spacing (as
// CGAL::remove_outliers and CGAL::compute_average_spacing define them), on
// the kd-tree over `samples`. fraction() reports progress.
std::vector<std::uint8_t> find_outlier_samples(const std::vector<Point>& samples,
                                               const NearestSamples& tree, double factor,
                                               const std::function<void(double)>& fraction);

// Adds to `outlier` (flags over `samples`, which the kd-tree `tree` holds)
// the samples that stand off a cleanly sampled surface: next to them a
// plane fits the samples within a fraction of a spacing, yet no plane
// through them holds a patch of their nearest (outlier_removal.cpp). For
// clean samples only: on noisy ones it flags samples of the surface.
void flag_off_surface_samples(const std::vector<Point>& samples, const NearestSamples& tree,
                              std::vector<std::uint8_t>& outlier,
                              const std::function<void(double)>& fraction);

// Moves every sample onto the degree-2 jet surface fitted to those of its
// `neighbors` nearest samples on its own side of any sharp edge
// (edge_sides.h), `rounds` times. first_nearest, when not empty, holds the
// first round's neighbours (NearestSamples::of of every sample); later
// rounds search the moved samples. fraction() reports progress. Returns
// the mean distance a sample moved. `oriented`, when not empty, holds each
// sample's oriented input normal (zero: unknown); when neighbours agree on
// their side, each jet is also fitted to the neighbours facing its way
// (edge_sides.h same_facing). `edge_points`, when given, receives the
// points on the samples' sharp edges and corners that edge_samples.h
// adds, spaced half a spacing apart. On input whose noise level is about
// a spacing, each round also moves the samples it left past a sharp edge
// back onto the edge (edge_samples.h within_edges).
double smooth_samples(std::vector<Point>& samples, unsigned neighbors, unsigned rounds,
                      std::vector<std::vector<Index>> first_nearest,
                      const std::function<void(double)>& fraction,
                      std::vector<Point> oriented = {}, std::vector<Point>* edge_points = nullptr);

// The points edge_samples.h adds on the sharp edges and corners of samples
// that lie on their faces (clean ones, after outlier removal alone), found
// among each sample's `neighbors` nearest as smooth_samples' last round
// finds them, spaced half a spacing apart. `oriented`: as for smooth_samples.
std::vector<Point> edge_points_of_clean_samples(const std::vector<Point>& samples,
                                                unsigned neighbors, std::vector<Point> oriented,
                                                const std::function<void(double)>& fraction);

}  // namespace powercrust::internal
