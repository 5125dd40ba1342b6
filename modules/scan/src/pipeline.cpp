// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/pipeline.h"

#include <chrono>

#include "powercrust/error.h"
#include "powercrust/scan/pose_difference.h"
#include "powercrust/scan/scan_merge.h"
#include "scan_threads.h"

namespace powercrust::scan {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Keeps the listed samples of a scan, and their normals with them.
void keep_samples(Scan& scan, const std::vector<std::size_t>& kept) {
  std::vector<Point> points;
  std::vector<Eigen::Vector3d> normals;
  for (std::size_t i : kept) {
    points.push_back(scan.points[i]);
    if (!scan.normals.empty()) normals.push_back(scan.normals[i]);
  }
  scan.points = std::move(points);
  scan.normals = std::move(normals);
}

void filter_scans(std::vector<Scan>& scans, const PipelineOptions& o,
                  const StageProgress& progress) {
  report(progress, Stage::Filtering, 0, scans.size());
  if (o.filter)
    for_each_index(scans.size(), o.registration.threads, [&](std::size_t s) {
      keep_samples(scans[s], outlier_free_indices(scans[s].points, o.outliers));
    });
  report(progress, Stage::Filtering, scans.size(), scans.size());
}

// A scan's normals as read (a file's own, or its range grid's, which face
// the scanner) in the world frame; zero where it has none.
std::vector<Point> world_normals(const Scan& scan) {
  std::vector<Eigen::Vector3d> normals = scan.normals;
  normals.resize(scan.points.size(), Eigen::Vector3d::Zero());
  std::vector<Point> out;
  out.reserve(normals.size());
  for (const Eigen::Vector3d& n : normals) out.push_back(scan.pose.linear() * n);
  return out;
}

OrientedPoints merge_scans(const std::vector<Scan>& scans, const PipelineReport& r, double leaf,
                           const StageProgress& progress) {
  report(progress, Stage::Merging, 0, 2);
  std::vector<Point> all, normals;
  bool any_normals = false;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    if (r.scans[s].left_out) continue;
    const auto world = scans[s].world_points();
    all.insert(all.end(), world.begin(), world.end());
    const auto world_n = world_normals(scans[s]);
    normals.insert(normals.end(), world_n.begin(), world_n.end());
    any_normals = any_normals || !scans[s].normals.empty();
  }
  if (!any_normals) normals.clear();
  report(progress, Stage::Merging, 1, 2);
  OrientedPoints merged = voxel_merge(all, normals, leaf);
  report(progress, Stage::Merging, 2, 2);
  return merged;
}

// Pose search, where asked for. Scans it cannot place are left out of
// everything that follows.
std::vector<std::size_t> search_poses(std::vector<Scan>& scans, const PipelineOptions& o,
                                      const StageProgress& progress, PipelineReport& r) {
  std::vector<std::size_t> active;
  if (!o.find_poses || scans.size() < 2) {
    for (std::size_t s = 0; s < scans.size(); ++s) active.push_back(s);
    return active;
  }
  const auto start = std::chrono::steady_clock::now();
  const PoseSearchReport search = find_poses(scans, o.registration.anchor, o.search, progress);
  r.poses_searched = true;
  r.pairs_tried = search.pairs_tried;
  r.pairs_kept = search.edges;
  r.feature_voxel = search.voxel;
  r.notes.insert(r.notes.end(), search.notes.begin(), search.notes.end());
  for (std::size_t s = 0; s < scans.size(); ++s) {
    r.scans[s].pose_searched = true;
    r.scans[s].placed_against = search.tree.parent[s];
    r.scans[s].left_out = !search.tree.placed[s];
    if (search.tree.placed[s]) active.push_back(s);
  }
  r.stage_seconds[int(Stage::PoseSearch)] = seconds_since(start);
  return active;
}

// Registration of the active scans (the anchor first among them).
void register_active(std::vector<Scan>& scans, const std::vector<std::size_t>& active,
                     const PipelineOptions& o, const StageProgress& progress, PipelineReport& r) {
  std::vector<Scan> subset;
  RegistrationOptions ro = o.registration;
  for (std::size_t k = 0; k < active.size(); ++k) {
    if (active[k] == o.registration.anchor) ro.anchor = k;
    subset.push_back(std::move(scans[active[k]]));
  }
  const RegistrationReport reg = register_scans(subset, ro, progress);
  for (int s = 0; s < kStageCount; ++s) r.stage_seconds[s] += reg.stage_seconds[s];
  r.notes.insert(r.notes.end(), reg.notes.begin(), reg.notes.end());
  r.spacing = reg.spacing;
  r.global = reg.global;
  r.normals_given = reg.normals_given;
  r.normals_fitted = reg.normals_fitted;
  for (std::size_t k = 0; k < active.size(); ++k) {
    ScanAlignment a = reg.scans[k];
    for (std::size_t& n : a.neighbours) n = active[n];  // back to the caller's numbering
    r.scans[active[k]].alignment = a;
    if (!a.reached) {
      r.scans[active[k]].left_out = true;
      r.notes.push_back(subset[k].name + " overlaps no scan linked to " +
                        subset[ro.anchor].name + ": left out");
    }
    scans[active[k]] = std::move(subset[k]);
  }
}

// The common frame of the final and the given poses. Refined given poses:
// where the anchor was given (refinement never moves it). Poses found from
// the data: the frame that fits the given ones best (pose_difference.h), so
// that no one scan's error is charged to all the others.
Pose common_frame(const std::vector<Scan>& scans, std::size_t anchor, const PipelineReport& r) {
  if (!r.poses_searched) return scans[anchor].initial_pose * scans[anchor].pose.inverse();
  std::vector<Pose> found, given;
  std::vector<const std::vector<Point>*> points;
  std::vector<std::size_t> placed;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    found.push_back(scans[s].pose);
    given.push_back(scans[s].initial_pose);
    points.push_back(&scans[s].points);
    if (!r.scans[s].left_out) placed.push_back(s);
  }
  return best_fit_frame(found, given, points, placed);
}

void compare_with_given(const std::vector<Scan>& scans, std::size_t anchor, PipelineReport& r) {
  const Pose frame = common_frame(scans, anchor, r);
  for (std::size_t s = 0; s < scans.size(); ++s) {
    ScanSummary& m = r.scans[s];
    m.given = scans[s].initial_pose;
    m.pose = scans[s].pose;
    const Pose placed = frame * scans[s].pose;
    m.rotation_to_given = rotation_degrees(placed, m.given);
    m.offset_to_given = largest_offset(placed, m.given, scans[s].points);
    m.centre_offset_to_given = centre_offset(placed, m.given, scans[s].points);
  }
}

}  // namespace

PipelineResult process_scans(std::vector<Scan> scans, const PipelineOptions& o,
                             const StageProgress& progress) {
  if (scans.empty()) throw powercrust::Error("no scans");
  if (o.registration.anchor >= scans.size()) throw powercrust::Error("anchor scan out of range");
  PipelineResult result;
  PipelineReport& r = result.report;
  for (const Scan& scan : scans) {
    r.scans.push_back({});
    r.scans.back().name = scan.name;
    r.scans.back().points_read = scan.points.size();
  }
  auto start = std::chrono::steady_clock::now();
  filter_scans(scans, o, progress);
  r.stage_seconds[int(Stage::Filtering)] = seconds_since(start);
  const std::vector<std::size_t> active = search_poses(scans, o, progress, r);
  for (std::size_t s = 0; s < scans.size(); ++s) r.scans[s].found = scans[s].pose;
  register_active(scans, active, o, progress, r);
  compare_with_given(scans, o.registration.anchor, r);
  for (std::size_t s = 0; s < scans.size(); ++s) {
    r.scans[s].points_kept = scans[s].points.size();
    r.points_read += r.scans[s].points_read;
    r.points_kept += r.scans[s].points_kept;
    r.scans_left_out += r.scans[s].left_out ? 1 : 0;
  }
  start = std::chrono::steady_clock::now();
  r.leaf = o.voxel_leaf > 0 ? o.voxel_leaf : o.leaf_factor * r.spacing;
  OrientedPoints merged = merge_scans(scans, r, r.leaf, progress);
  result.points = std::move(merged.points);
  result.normals = std::move(merged.normals);
  r.points_merged = result.points.size();
  r.merged_spacing = median_spacing(result.points);
  r.stage_seconds[int(Stage::Merging)] = seconds_since(start);
  result.scans = std::move(scans);
  return result;
}

PipelineResult run_pipeline(const PipelineInput& input, const PointReader& reader,
                            const PipelineOptions& o, const StageProgress& progress) {
  if (input.conf.empty() == input.point_files.empty())
    throw powercrust::Error("give either one .conf file or point files");
  const auto start = std::chrono::steady_clock::now();
  const auto step = [&](std::size_t done, std::size_t total) {
    report(progress, Stage::Reading, done, total);
  };
  std::vector<std::string> notes;
  std::vector<Scan> scans;
  report(progress, Stage::Reading, 0, 1);
  if (!input.conf.empty()) {
    const ConfFile conf = read_conf_file(input.conf);
    notes = conf.notes;
    scans = load_conf_scans(conf, reader, step);
  } else {
    scans = load_point_files(input.point_files, reader, step);
  }
  const double reading = seconds_since(start);
  PipelineResult result = process_scans(std::move(scans), o, progress);
  result.report.stage_seconds[int(Stage::Reading)] = reading;
  result.report.notes.insert(result.report.notes.begin(), notes.begin(), notes.end());
  return result;
}

}  // namespace powercrust::scan
