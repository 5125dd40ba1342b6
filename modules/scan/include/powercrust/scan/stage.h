// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <functional>

namespace powercrust::scan {

// The steps of the scan pipeline, in the order they run.
enum class Stage {
  Reading,          // reading the scan files
  Filtering,        // statistical outlier removal, per scan
  PoseSearch,       // scans without poses: features, pairwise coarse alignment, pose graph
  Surfaces,         // k-d trees and normals, per scan; which scans overlap
  ResidualsBefore,  // alignment residuals at the given poses
  Pairwise,         // each scan ICP'd against its overlapping neighbours
  Global,           // global refinement (rounds against all neighbours, or LUM)
  ResidualsAfter,   // alignment residuals at the refined poses
  Merging,          // voxel merge of the aligned scans
};
constexpr int kStageCount = 9;

const char* stage_name(Stage stage);

// Called as work advances: `done` of `total` items (scans, rounds) of a
// stage are finished; every stage reports done == total when it ends. The
// library never prints: the caller decides what to show.
using StageProgress = std::function<void(Stage stage, std::size_t done, std::size_t total)>;

// Calls progress when it is set.
inline void report(const StageProgress& progress, Stage stage, std::size_t done,
                   std::size_t total) {
  if (progress) progress(stage, done, total);
}

}  // namespace powercrust::scan
