// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>

namespace powercrust {

// The steps of the algorithm (§5), in the order they run.
enum class Phase {
  Preparing,     // validating and de-duplicating the samples
  Denoising,     // removing outliers and smoothing (Options::outlier_factor, smoothing_neighbors)
  Delaunay,      // Delaunay triangulation of samples + box corners
  Poles,         // two poles per sample (§5.1)
  PowerDiagram,  // regular triangulation of the polar balls
  Labeling,      // inner/outer labeling (§5.2, Fig. 8)
  Refinement,    // offset and simplification of the balls, new power diagram (§7.2, §7.3)
  Crust,         // power-diagram faces between inner and outer cells
  PowerShape,    // regular-triangulation simplices between inner poles
};
constexpr int kPhaseCount = 9;

const char* phase_name(Phase phase);

// Called by the library as work advances; fraction is in [0, 1] within the
// phase, and every phase reports 0 when it starts and 1 when it ends.
// The library never prints: a front end decides what to show.
using ProgressCallback = std::function<void(Phase phase, double fraction)>;

}  // namespace powercrust
