// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "outlier_filter.h"
#include "registration.h"
#include "scan.h"
#include "stage.h"

namespace scan2solid {

// Range scans in, one clean point cloud out: outlier removal per scan,
// alignment refinement, voxel merge.
struct PipelineOptions {
  bool filter = true;
  OutlierOptions outliers;
  RegistrationOptions registration;
  // Merge leaf in world units; 0 = leaf_factor x the measured sample spacing.
  double voxel_leaf = 0;
  double leaf_factor = 1.5;
};

struct ScanSummary {
  std::string name;
  std::size_t points_read = 0;
  std::size_t points_kept = 0;  // after outlier removal
  ScanAlignment alignment;
};

struct PipelineReport {
  std::vector<ScanSummary> scans;
  std::vector<std::string> notes;
  double spacing = 0;  // median sample spacing within a scan
  double leaf = 0;     // merge leaf used
  std::size_t points_read = 0, points_kept = 0, points_merged = 0;
  double merged_spacing = 0;  // median nearest-neighbour spacing of the output
  std::array<double, kStageCount> stage_seconds{};
};

struct PipelineResult {
  std::vector<Point> points;  // merged, world frame
  std::vector<Scan> scans;    // filtered, with refined poses
  PipelineReport report;
};

// Where the scans come from: a .conf file, or point files already in one
// frame (exactly one of the two).
struct PipelineInput {
  std::string conf;
  std::vector<std::string> point_files;
};

// Reads the scans (through `reader`) and runs process_scans. Conf notes
// (ignored lines) go to the report's notes.
PipelineResult run_pipeline(const PipelineInput& input, const PointReader& reader,
                            const PipelineOptions& options = {},
                            const StageProgress& progress = {});

// The pipeline on scans already read.
PipelineResult process_scans(std::vector<Scan> scans, const PipelineOptions& options = {},
                             const StageProgress& progress = {});

}  // namespace scan2solid
