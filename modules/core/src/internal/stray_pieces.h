// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/pole_set.h"
#include "internal/power_diagram.h"
#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

struct StrayPieceCounts {
  std::size_t components_removed = 0;
  std::size_t voids_filled = 0;
};

// Reports Phase::Labeling at fractions 0.8-0.99 along the way.
// Relabels the poles of stray pieces (Options::min_component_volume,
// Options::keep_voids) on the power diagram of all poles, appending one
// Repair per relabeled pole. reference is any point near the samples: the
// apex of the volume sums, chosen near the data for precision.
StrayPieceCounts remove_stray_pieces(const PoleSet& poles, const PowerDiagram& diagram,
                                     const Point& reference, const Options& options,
                                     std::vector<PoleLabel>& labels,
                                     std::vector<Repair>& repairs,
                                     const ProgressCallback& progress = {});

}  // namespace powercrust::internal
