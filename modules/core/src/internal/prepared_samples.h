// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include <Eigen/Geometry>

#include "internal/nearest_samples.h"
#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// The input after validation: finite coordinates, exact duplicates merged,
// at least four points not all on one plane.
struct PreparedSamples {
  std::vector<Point> samples;
  std::vector<Index> input_to_sample;
  std::size_t duplicates = 0;
  Eigen::AlignedBox3d bounds;
};

// Throws powercrust::Error when the points cannot bound a solid.
PreparedSamples prepare_samples(const std::vector<Point>& points);

// Options::outlier_factor and Options::smoothing_neighbors, when set; then
// the same checks again. Input points dropped map to kNoSample. `tree` is
// over prepared.samples as they come in (nearest_samples.h). `oriented`:
// the samples' oriented input normals (zero: unknown) for the smoothing,
// or empty.
void denoise_samples(PreparedSamples& prepared, const NearestSamples& tree, const Options& options,
                     const std::vector<Point>& oriented, Statistics& stats,
                     const ProgressCallback& report);

// Per sample, 1 if no input point maps to it: an edge or corner point the
// denoising added. Empty if it added none.
std::vector<std::uint8_t> constructed_samples(const PreparedSamples& prepared);

}  // namespace powercrust::internal
