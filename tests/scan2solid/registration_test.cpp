// SPDX-License-Identifier: GPL-3.0-or-later
// Registration on two real scans: a deliberately perturbed bun045 comes
// back onto bun000.
#include <cmath>

#include <gtest/gtest.h>

#include "bunny_data.h"
#include "powercrust/scan/registration.h"

namespace powercrust::scan {
namespace {

Point centroid(const std::vector<Point>& points) {
  Point c = Point::Zero();
  for (const Point& p : points) c += p;
  return c / double(points.size());
}

// 2 degrees about a tilted axis through the scan's centre, then 2 mm.
Pose perturbation(const Point& centre) {
  const Eigen::AngleAxisd turn(2.0 * M_PI / 180.0, Eigen::Vector3d(0.3, 1.0, 0.2).normalized());
  return Eigen::Translation3d(Eigen::Vector3d(1, -1, 1).normalized() * 0.002) *
         Eigen::Translation3d(centre) * turn * Eigen::Translation3d(-centre);
}

double largest_offset(const Scan& scan, const Pose& a, const Pose& b) {
  double worst = 0;
  for (std::size_t i = 0; i < scan.points.size(); i += 50)
    worst = std::max(worst, (a * scan.points[i] - b * scan.points[i]).norm());
  return worst;
}

class TwoScans : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scans_ = new std::vector<Scan>(test::load_bunny_scans({"bun000.ply", "bun045.ply"}));
  }
  static void TearDownTestSuite() { delete scans_; }
  // The two scans with bun045 moved off; returns where the conf puts it.
  static Pose perturbed(std::vector<Scan>& scans) {
    scans = *scans_;
    const Pose conf = scans[1].pose;
    scans[1].pose = perturbation(centroid(scans[1].world_points())) * conf;
    return conf;
  }
  static std::vector<Scan>* scans_;
};
std::vector<Scan>* TwoScans::scans_ = nullptr;

TEST_F(TwoScans, RecoversPerturbedPose) {
  std::vector<Scan> scans;
  const Pose conf = perturbed(scans);
  ASSERT_GT(largest_offset(scans[1], scans[1].pose, conf),
            0.004);  // a real offset: > 4 mm somewhere

  const RegistrationReport report = register_scans(scans);
  const ScanAlignment& moved = report.scans[1];
  RecordProperty("residual_before_mm", std::to_string(moved.residual_before * 1e3));
  RecordProperty("residual_after_mm", std::to_string(moved.residual_after * 1e3));
  EXPECT_GT(moved.residual_before, 0.0003);
  EXPECT_LT(moved.residual_after, 0.0002);
  EXPECT_GT(moved.overlap_after, 0.8);
  EXPECT_TRUE(scans[0].pose.isApprox(scans[0].initial_pose));  // the anchor stays
  // Back where Stanford's alignment put it, to a fraction of a millimetre.
  EXPECT_LT(largest_offset(scans[1], scans[1].pose, conf), 0.0005);
}

TEST_F(TwoScans, KeepsAGoodAlignment) {
  std::vector<Scan> scans = *scans_;
  const RegistrationReport report = register_scans(scans);
  EXPECT_GT(report.spacing, 0.0001);
  EXPECT_LT(report.spacing, 0.002);
  EXPECT_LT(report.scans[1].residual_before, 0.0002);
  EXPECT_LT(report.scans[1].residual_after, report.scans[1].residual_before * 1.2);
  ASSERT_EQ(report.scans[1].neighbours.size(), 1u);
  EXPECT_EQ(report.scans[1].neighbours[0], 0u);
}

TEST_F(TwoScans, ReportsWhichNormalsWereReadAndWhichFitted) {
  std::vector<Scan> scans = *scans_;
  scans[0].normals.assign(scans[0].points.size(), Eigen::Vector3d::UnitZ());
  scans[0].normals[0] = Eigen::Vector3d::Zero();  // no normal there: fitted
  const RegistrationReport report = register_scans(scans);
  EXPECT_EQ(report.normals_given, scans[0].points.size() - 1);
  EXPECT_EQ(report.normals_fitted, scans[1].points.size() + 1);
  EXPECT_EQ(report.global, GlobalMethod::Joint);  // Auto
}

TEST_F(TwoScans, NoRefineOnlyMeasures) {
  std::vector<Scan> scans = *scans_;
  RegistrationOptions options;
  options.refine = false;
  const RegistrationReport report = register_scans(scans, options);
  EXPECT_TRUE(scans[1].pose.isApprox(scans[1].initial_pose));
  EXPECT_DOUBLE_EQ(report.scans[1].residual_before, report.scans[1].residual_after);
}

TEST_F(TwoScans, LumAlsoRecoversPerturbedPose) {
  std::vector<Scan> scans;
  perturbed(scans);
  RegistrationOptions options;
  options.global = GlobalMethod::Lum;
  const RegistrationReport report = register_scans(scans, options);
  EXPECT_LT(report.scans[1].residual_after, 0.0002);
}

TEST_F(TwoScans, PclIcpAlsoRecoversPerturbedPose) {
  std::vector<Scan> scans;
  const Pose conf = perturbed(scans);
  RegistrationOptions options;
  options.icp_method = IcpMethod::Pcl;
  const RegistrationReport report = register_scans(scans, options);
  EXPECT_LT(report.scans[1].residual_after, 0.0002);
  EXPECT_GT(report.scans[1].overlap_after, 0.8);
  EXPECT_LT(largest_offset(scans[1], scans[1].pose, conf), 0.0005);
}

}  // namespace
}  // namespace powercrust::scan
