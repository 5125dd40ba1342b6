// SPDX-License-Identifier: GPL-3.0-or-later
// Merging overlapping scans keeps one scan's density, and the outlier
// filter drops stray points only.
#include <gtest/gtest.h>

#include "bunny_data.h"
#include "powercrust/scan/outlier_filter.h"
#include "powercrust/scan/pipeline.h"
#include "powercrust/error.h"
#include "powercrust/scan/scan_merge.h"

namespace powercrust::scan {
namespace {

std::vector<Point> grid(int n, double step, const Point& offset) {
  std::vector<Point> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) out.push_back(offset + Point(i * step, j * step, 0));
  return out;
}

TEST(VoxelMerge, TwoCopiesOfAPlaneBecomeOne) {
  std::vector<Point> points = grid(100, 1.0, Point(0.05, 0.05, 0));
  const std::vector<Point> second = grid(100, 1.0, Point(0.35, 0.4, 0.01));  // shifted copy
  points.insert(points.end(), second.begin(), second.end());
  const std::vector<Point> merged = voxel_merge(points, 1.0);
  EXPECT_LE(merged.size(), 101u * 101u);
  EXPECT_GE(merged.size(), 100u * 100u);
  EXPECT_GT(median_spacing(merged), 0.9);  // the copies are averaged, not kept side by side
}

TEST(VoxelMerge, RejectsBadLeaf) {
  EXPECT_THROW(voxel_merge({Point(0, 0, 0)}, 0.0), powercrust::Error);
  EXPECT_THROW(voxel_merge({Point(0, 0, 0), Point(1e9, 0, 0)}, 1e-6), powercrust::Error);
}

TEST(OutlierFilter, DropsStrayPointsOnly) {
  std::vector<Point> points = grid(60, 0.001, Point::Zero());
  const std::size_t clean = points.size();
  points.push_back(Point(0.03, 0.03, 0.02));  // 2 cm above a 1 mm grid
  points.push_back(Point(-0.05, 0.01, 0.0));
  const std::vector<Point> kept = remove_outliers(points);
  EXPECT_EQ(kept.size(), clean);
}

TEST(Pipeline, TwoBunnyScansMergeToOneScanDensity) {
  std::vector<Scan> scans = test::load_bunny_scans({"bun000.ply", "bun045.ply"});
  const std::size_t sum = scans[0].points.size() + scans[1].points.size();
  PipelineOptions options;
  options.registration.refine = false;  // the conf poses are good: merging alone
  std::size_t merging_reports = 0;
  const PipelineResult result = process_scans(
      scans, options,
      [&](Stage stage, std::size_t, std::size_t) { merging_reports += stage == Stage::Merging; });
  const PipelineReport& r = result.report;
  RecordProperty("points_read", std::to_string(r.points_read));
  RecordProperty("points_merged", std::to_string(r.points_merged));
  EXPECT_EQ(r.points_read, sum);
  EXPECT_LE(r.points_kept, r.points_read);
  EXPECT_GT(r.points_kept, r.points_read * 95 / 100);  // filtering is gentle
  EXPECT_EQ(result.points.size(), r.points_merged);
  // bun045 lies 94 % over bun000: the merge is close to one scan, not two.
  EXPECT_LT(r.points_merged, sum * 7 / 10);
  EXPECT_GE(r.merged_spacing, r.spacing);  // no denser than a single scan
  EXPECT_GT(merging_reports, 0u);
}

}  // namespace
}  // namespace powercrust::scan
