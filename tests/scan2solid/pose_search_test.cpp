// SPDX-License-Identifier: GPL-3.0-or-later
// Scans without poses: the pose search (FPFH + SampleConsensusPrerejective,
// ICP-verified pairs, spanning tree) on the bundled bunny scans, given at
// the identity or in arbitrary frames, must land within 1 mm and 1 degree
// of bun.conf (scan 0 fixes the common frame); a scan that overlaps none
// is named and left out.
#include <cmath>

#include <gtest/gtest.h>

#include "bunny_data.h"
#include "powercrust/scan/pipeline.h"
#include "powercrust/scan/pose_difference.h"
#include "powercrust/scan/scan_chain.h"

namespace powercrust::scan {
namespace {

// Three scans that overlap pairwise (front, 45 degrees, 315 degrees).
const std::vector<std::string> kFiles = {"bun000.ply", "bun045.ply", "bun315.ply"};

class PoseSearch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { scans_ = new std::vector<Scan>(test::load_bunny_scans(kFiles)); }
  static void TearDownTestSuite() { delete scans_; }
  static std::vector<Scan>* scans_;  // initial_pose: the conf's
};
std::vector<Scan>* PoseSearch::scans_ = nullptr;

PipelineOptions searching() {
  PipelineOptions o;
  o.find_poses = true;
  return o;
}

TEST_F(PoseSearch, IdentityPosesComeBackToTheConf) {
  std::vector<Scan> scans = *scans_;
  for (Scan& s : scans) s.pose = Pose::Identity();  // what a folder of scans gives
  const PipelineResult result = process_scans(scans, searching());
  ASSERT_TRUE(result.report.poses_searched);
  for (const ScanSummary& s : result.report.scans) {
    RecordProperty(s.name + "_offset_mm", std::to_string(s.offset_to_given * 1e3));
    EXPECT_FALSE(s.left_out) << s.name;
    EXPECT_LT(s.rotation_to_given, 1.0) << s.name;
    EXPECT_LT(s.offset_to_given, 0.001) << s.name;
    EXPECT_LT(s.alignment.residual_after, 0.00015) << s.name;  // at the scanner's noise
  }
  // The search really had work to do: bun045 is turned by 34 degrees.
  EXPECT_GT(rotation_degrees(scans[0].initial_pose, scans[1].initial_pose), 30.0);
}

// The filter, the trees and features, the pairs' verifying ICP, the
// overlaps, residuals and joint matching run on worker threads; the
// RANSAC one pair at a time. Every pose and merged sample must come out
// the same, bit for bit, on one thread and on three.
TEST_F(PoseSearch, PosesAndSamplesAreTheSameForAnyThreadCount) {
  std::vector<Scan> scans = *scans_;
  for (Scan& s : scans) s.pose = Pose::Identity();
  std::vector<PipelineResult> results;
  for (unsigned threads : {1u, 3u}) {
    PipelineOptions o = searching();
    o.search.threads = o.registration.threads = threads;
    results.push_back(process_scans(scans, o));
  }
  for (std::size_t s = 0; s < scans.size(); ++s) {
    EXPECT_TRUE(results[0].report.scans[s].found.matrix() ==
                results[1].report.scans[s].found.matrix()) << scans[s].name;
    EXPECT_TRUE(results[0].report.scans[s].pose.matrix() ==
                results[1].report.scans[s].pose.matrix()) << scans[s].name;
    EXPECT_EQ(results[0].report.scans[s].alignment.residual_after,
              results[1].report.scans[s].alignment.residual_after) << scans[s].name;
  }
  EXPECT_EQ(results[0].points, results[1].points);
  EXPECT_EQ(results[0].report.pairs_kept.size(), results[1].report.pairs_kept.size());
}

// The same scans as PCL clouds, each in an arbitrary frame of its own.
TEST_F(PoseSearch, ArbitraryFramesThroughThePclInterface) {
  std::vector<CloudScan> clouds;
  std::vector<Pose> moved;  // scan frame -> the frame its cloud is given in
  for (std::size_t s = 0; s < scans_->size(); ++s) {
    Pose m = Pose::Identity();
    m.rotate(Eigen::AngleAxisd(0.7 + 1.3 * double(s), Eigen::Vector3d(1, 2, 3 - double(s)).normalized()));
    m.pretranslate(Eigen::Vector3d(0.05 * double(s), -0.1, 0.2));
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (const Point& p : (*scans_)[s].points) {
      const Eigen::Vector3d q = m * p;
      cloud->push_back(pcl::PointXYZ(float(q.x()), float(q.y()), float(q.z())));
    }
    clouds.push_back({(*scans_)[s].name, cloud, Pose::Identity()});
    moved.push_back(m);
  }
  const ChainResult out = align_and_merge(clouds, searching());
  ASSERT_EQ(out.poses.size(), 3u);
  ASSERT_TRUE(out.merged && out.merged->size() > 30000);
  // In the conf's frame with scan 0 fixed: conf_s = G * found_s * moved_s.
  const Pose g = (*scans_)[0].initial_pose * (out.poses[0] * moved[0]).inverse();
  for (std::size_t s = 1; s < 3; ++s) {
    const Pose placed = g * out.poses[s] * moved[s];
    EXPECT_LT(rotation_degrees(placed, (*scans_)[s].initial_pose), 1.0) << s;
    EXPECT_LT(largest_offset(placed, (*scans_)[s].initial_pose, (*scans_)[s].points), 0.001) << s;
  }
  for (const pcl::PointNormal& p : out.merged->points)
    ASSERT_NEAR(p.getNormalVector3fMap().norm(), 1.0f, 1e-3f);
}

// A patch of a sphere far from the bunny overlaps nothing.
Scan stray_patch() {
  Scan s;
  s.name = "stray.xyz";
  for (int i = 0; i < 80; ++i)
    for (int j = 0; j < 80; ++j) {
      const double a = 0.02 * (i - 40), b = 0.02 * (j - 40);
      s.points.emplace_back(0.05 * std::sin(a) + 3.0, 0.05 * std::sin(b), 0.05 * std::cos(a) * std::cos(b));
    }
  return s;
}

bool noted(const PipelineReport& r, const std::string& name) {
  for (const std::string& n : r.notes)
    if (n.find(name) != std::string::npos && n.find("left out") != std::string::npos) return true;
  return false;
}

TEST_F(PoseSearch, IsolatedScanIsNamedAndLeftOut) {
  std::vector<Scan> scans = {(*scans_)[0], (*scans_)[1], stray_patch()};
  const PipelineResult result = process_scans(scans, searching());
  const PipelineReport& r = result.report;
  EXPECT_TRUE(r.scans[2].left_out);
  EXPECT_FALSE(r.scans[0].left_out);
  EXPECT_FALSE(r.scans[1].left_out);
  EXPECT_EQ(r.scans_left_out, 1u);
  EXPECT_TRUE(noted(r, "stray.xyz"));
  for (const Point& p : result.points) ASSERT_LT(p.x(), 1.0);  // none of its points merged
}

// With poses given (a .conf), a scan that overlaps no other is left out too.
TEST_F(PoseSearch, IsolatedScanWithGivenPosesIsLeftOut) {
  std::vector<Scan> scans = {(*scans_)[0], (*scans_)[1], (*scans_)[2]};
  scans[2].pose.pretranslate(Eigen::Vector3d(1.0, 0, 0));  // a metre off: a wrong pose
  scans[2].initial_pose = scans[2].pose;
  const PipelineResult result = process_scans(scans, PipelineOptions{});
  EXPECT_TRUE(result.report.scans[2].left_out);
  EXPECT_FALSE(result.report.scans[1].left_out);
  EXPECT_TRUE(noted(result.report, "bun315.ply"));
  std::size_t merged_from_far = 0;
  for (const Point& p : result.points) merged_from_far += p.x() > 0.5 ? 1 : 0;
  EXPECT_EQ(merged_from_far, 0u);
}

}  // namespace
}  // namespace powercrust::scan
