// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "conf_file.h"
#include "scan_pose.h"

namespace scan2solid {

// One range scan: its samples in the scan's own frame and where it sits.
// Registration changes only `pose`; filtering only `points`.
struct Scan {
  std::string name;                      // file name, for reports
  std::vector<Point> points;             // scan frame
  Pose initial_pose = Pose::Identity();  // from the conf (identity without one)
  Pose pose = Pose::Identity();          // current estimate

  std::vector<Point> world_points() const { return transformed(points, pose); }
};

// Reads the samples of one point file (its vertices; faces are ignored).
// Throws powercrust::Error naming the file when it cannot be read.
using PointReader = std::function<std::vector<Point>(const std::string& path)>;

// The default reader: PLY (ascii or binary, Stanford range_grid allowed)
// through PCL. The scan2solid app uses the mesh module's reader instead.
std::vector<Point> read_ply_points(const std::string& path);

// Builds the scans of a conf file (poses from it), or of plain point files
// given in world coordinates (identity poses). `progress(done, total)` is
// called after each file.
std::vector<Scan> load_conf_scans(
    const ConfFile& conf, const PointReader& reader,
    const std::function<void(std::size_t, std::size_t)>& progress = {});
std::vector<Scan> load_point_files(
    const std::vector<std::string>& paths, const PointReader& reader,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace scan2solid
