// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "powercrust/scan/conf_file.h"
#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// One range scan: its samples in the scan's own frame and where it sits.
// Registration changes only `pose`; filtering only `points`.
struct Scan {
  std::string name;                      // file name, for reports
  std::vector<Point> points;             // scan frame
  // Unit normals in the scan frame, one per point, as read (a file's own
  // normals, or the range grid's: range_grid_normals.h); a zero vector, or
  // none at all, leaves that normal to a fit in space (scan_surface.h).
  std::vector<Eigen::Vector3d> normals;
  Pose initial_pose = Pose::Identity();  // from the conf (identity without one)
  Pose pose = Pose::Identity();          // current estimate

  std::vector<Point> world_points() const { return transformed(points, pose); }
};

// What a reader gives: the samples, and their normals where it knows them
// (empty, or one per sample). Made from a plain point list too.
struct ScanPoints {
  ScanPoints(std::vector<Point> p = {}, std::vector<Eigen::Vector3d> n = {})
      : points(std::move(p)), normals(std::move(n)) {}
  std::vector<Point> points;
  std::vector<Eigen::Vector3d> normals;
};

// Reads the samples of one point file (its vertices; faces are ignored).
// Throws powercrust::Error naming the file when it cannot be read.
using PointReader = std::function<ScanPoints(const std::string& path)>;

// The readers of this module, all throwing powercrust::Error
// ("path[:line]: reason") on a missing, malformed or empty file:
//   .ply  ascii or binary, Stanford range_grid allowed (pcl::PLYReader);
//   .pcd  ascii, binary or binary_compressed (pcl::PCDReader);
//   .xyz  (.txt .pts) text, "x y z [more columns ignored]" per line, '#' comments.
// read_scan_points picks one by the extension (case-insensitive). Points
// with a non-finite coordinate (empty range-grid cells) are dropped.
std::vector<Point> read_ply_points(const std::string& path);
std::vector<Point> read_pcd_points(const std::string& path);
std::vector<Point> read_xyz_points(const std::string& path);
std::vector<Point> read_scan_points(const std::string& path);

// Builds the scans of a conf file (poses from it), or of plain point files
// given in world coordinates (identity poses). `progress(done, total)` is
// called after each file.
std::vector<Scan> load_conf_scans(
    const ConfFile& conf, const PointReader& reader,
    const std::function<void(std::size_t, std::size_t)>& progress = {});
std::vector<Scan> load_point_files(
    const std::vector<std::string>& paths, const PointReader& reader,
    const std::function<void(std::size_t, std::size_t)>& progress = {});

}  // namespace powercrust::scan
