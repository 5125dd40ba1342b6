// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "internal/pole_set.h"
#include "internal/power_diagram.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

struct ThinHandleCounts {
  std::size_t bridges_cut = 0;     // inner poles relabeled outer
  std::size_t tunnels_filled = 0;  // outer poles relabeled inner
};

// Removes every handle of the solid, of any length, whose thinnest cut is
// below size_factor times the local sample spacing: first the bridges (the
// inner side's loops), then the tunnels (the outer side's loops). Handles
// spanned by balls larger than that, like a torus's, stay.
// Reports Phase::Labeling at fractions 0.6-0.8 along the way.
ThinHandleCounts remove_thin_handles(const PoleSet& poles, const PowerDiagram& diagram,
                                     double size_factor, std::vector<PoleLabel>& labels,
                                     const ProgressCallback& progress = {});

}  // namespace powercrust::internal
