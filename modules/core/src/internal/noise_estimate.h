// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Options::noise_auto: how noisy the samples are, measured from the samples
// themselves before the Delaunay triangulation, and the noise handling that
// measure calls for.
#include "internal/nearest_samples.h"
#include "powercrust/options.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// Measures the noise level and the outlier fraction (Statistics::NoiseEstimate)
// on up to kNoiseProbes samples spread evenly over the input order; `nearest`
// is the kd-tree over `samples`.
NoiseEstimate estimate_noise(const std::vector<Point>& samples, const NearestSamples& nearest);

// The noise ratio of one sample: the RMS residual of the degree-2 fit to the
// first 25 entries of `nearest` (the sample and its 24 nearest, nearest
// first) over the distance to the nearest. 0 when there are fewer.
double noise_ratio(const std::vector<Point>& samples, const std::vector<Index>& nearest);

// The median of v (the upper one of an even count); 0 when empty.
double median(std::vector<double> v);

// The options the reconstruction runs with: `given` where noise_auto is off
// or the estimate finds clean samples (so that clean input gives the same
// output as noise handling off), else `given` with the handling the
// estimate calls for added to it.
Options choose_noise_handling(const Options& given, const NoiseEstimate& estimate);

}  // namespace powercrust::internal
