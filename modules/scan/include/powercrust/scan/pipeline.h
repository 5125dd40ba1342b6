// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "powercrust/scan/outlier_filter.h"
#include "powercrust/scan/pose_search.h"
#include "powercrust/scan/registration.h"
#include "powercrust/scan/scan.h"
#include "powercrust/scan/stage.h"

namespace powercrust::scan {

// Range scans in, one clean point cloud out: outlier removal per scan,
// poses found where there are none, alignment refinement, voxel merge.
struct PipelineOptions {
  bool filter = true;
  OutlierOptions outliers;
  // true: the scans' poses are not known (a folder of scans, or a .conf
  // read with --ignore-poses): find them first (pose_search.h).
  bool find_poses = false;
  PoseSearchOptions search;
  RegistrationOptions registration;  // its threads also filter the scans side by side
  // Merge leaf in world units; 0 = leaf_factor x the measured sample spacing.
  double voxel_leaf = 0;
  double leaf_factor = 1.5;
};

struct ScanSummary {
  std::string name;
  std::size_t points_read = 0;
  std::size_t points_kept = 0;  // after outlier removal
  ScanAlignment alignment;
  Pose given = Pose::Identity();  // the pose it came with (identity without a .conf)
  Pose found = Pose::Identity();  // after the pose search (= given without one)
  Pose pose = Pose::Identity();   // final, after refinement
  // The final pose against the given one: rotation angle (degrees), largest
  // sample offset and the offset of the scan's centre. The common frame: the
  // anchor's given pose when the given poses were refined; the frame that
  // best fits the given poses when they were found from the data
  // (best_fit_frame).
  double rotation_to_given = 0, offset_to_given = 0, centre_offset_to_given = 0;
  bool pose_searched = false;  // found by the pose search
  std::size_t placed_against = 0;  // pose search: the scan it was aligned to
  // Overlaps no scan linked to the anchor: not merged (named in the notes).
  bool left_out = false;
};

struct PipelineReport {
  std::vector<ScanSummary> scans;
  std::vector<std::string> notes;
  double spacing = 0;  // median sample spacing within a scan
  double leaf = 0;     // merge leaf used
  std::size_t points_read = 0, points_kept = 0, points_merged = 0;
  std::size_t scans_left_out = 0;
  bool poses_searched = false;
  std::size_t pairs_tried = 0;   // pose search: pairs aligned coarsely
  std::vector<PairEdge> pairs_kept;  // and kept after their ICP (scan indices)
  double feature_voxel = 0;
  double merged_spacing = 0;  // median nearest-neighbour spacing of the output
  GlobalMethod global = GlobalMethod::None;  // the global step that ran
  std::size_t normals_given = 0, normals_fitted = 0;  // see RegistrationReport
  std::array<double, kStageCount> stage_seconds{};
};

struct PipelineResult {
  std::vector<Point> points;  // merged, world frame (left-out scans not included)
  // Per merged point, the mean of its scans' normals (a file's own, or the
  // range grid's, which face the scanner: range_grid_normals.h), zero where
  // unknown or where they disagree; empty when no scan has normals.
  std::vector<Point> normals;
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

}  // namespace powercrust::scan
