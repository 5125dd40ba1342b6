// SPDX-License-Identifier: GPL-3.0-or-later
#include "pipeline.h"

#include <chrono>

#include "powercrust/error.h"
#include "scan_merge.h"

namespace scan2solid {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void filter_scans(std::vector<Scan>& scans, const PipelineOptions& o,
                  const StageProgress& progress) {
  report(progress, Stage::Filtering, 0, scans.size());
  for (std::size_t s = 0; s < scans.size(); ++s) {
    if (o.filter) scans[s].points = remove_outliers(scans[s].points, o.outliers);
    report(progress, Stage::Filtering, s + 1, scans.size());
  }
}

std::vector<Point> merge_scans(const std::vector<Scan>& scans, double leaf,
                               const StageProgress& progress) {
  report(progress, Stage::Merging, 0, 2);
  std::vector<Point> all;
  for (const Scan& scan : scans) {
    const auto world = scan.world_points();
    all.insert(all.end(), world.begin(), world.end());
  }
  report(progress, Stage::Merging, 1, 2);
  std::vector<Point> merged = voxel_merge(all, leaf);
  report(progress, Stage::Merging, 2, 2);
  return merged;
}

}  // namespace

PipelineResult process_scans(std::vector<Scan> scans, const PipelineOptions& o,
                             const StageProgress& progress) {
  if (scans.empty()) throw powercrust::Error("no scans");
  PipelineResult result;
  PipelineReport& r = result.report;
  for (const Scan& scan : scans) r.scans.push_back({scan.name, scan.points.size(), 0, {}});
  auto start = std::chrono::steady_clock::now();
  filter_scans(scans, o, progress);
  r.stage_seconds[int(Stage::Filtering)] = seconds_since(start);
  const RegistrationReport reg = register_scans(scans, o.registration, progress);
  for (int s = 0; s < kStageCount; ++s) r.stage_seconds[s] += reg.stage_seconds[s];
  r.notes.insert(r.notes.end(), reg.notes.begin(), reg.notes.end());
  r.spacing = reg.spacing;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    r.scans[s].points_kept = scans[s].points.size();
    r.scans[s].alignment = reg.scans[s];
    r.points_read += r.scans[s].points_read;
    r.points_kept += r.scans[s].points_kept;
  }
  start = std::chrono::steady_clock::now();
  r.leaf = o.voxel_leaf > 0 ? o.voxel_leaf : o.leaf_factor * r.spacing;
  result.points = merge_scans(scans, r.leaf, progress);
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

}  // namespace scan2solid
