// SPDX-License-Identifier: GPL-3.0-or-later
// The joint global step on the bunny's ring of 10 scans: it is the optimum
// of one objective, so starting from the conf or from poses knocked off it
// ends at the same poses, and it leaves the scans closer than the conf does.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "bunny_data.h"
#include "powercrust/scan/pose_difference.h"
#include "powercrust/scan/registration.h"

namespace powercrust::scan {
namespace {

const std::vector<std::string> kRing = {"bun000.ply", "bun045.ply", "bun090.ply", "bun180.ply",
                                        "bun270.ply", "bun315.ply", "chin.ply",   "ear_back.ply",
                                        "top2.ply",   "top3.ply"};

// Scan k (not the anchor) turned k/2 degrees about a tilted axis through its
// centre and moved k/4 mm: every scan off by a different amount.
void knock_off(std::vector<Scan>& scans) {
  for (std::size_t k = 1; k < scans.size(); ++k) {
    Point centre = Point::Zero();
    for (const Point& p : scans[k].world_points()) centre += p;
    centre /= double(scans[k].points.size());
    const double degrees = 0.5 * double(k);
    const Eigen::AngleAxisd turn(degrees * M_PI / 180,
                                 Eigen::Vector3d(0.2, 1.0, 0.4 - 0.1 * double(k)).normalized());
    const Eigen::Vector3d shift = Eigen::Vector3d(1, -1, 0.5).normalized() * 0.00025 * double(k);
    scans[k].pose = Eigen::Translation3d(shift + centre) * turn * Eigen::Translation3d(-centre) *
                    scans[k].pose;
  }
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return sum / double(v.size());
}

TEST(JointAlignment, BunnyRingEndsAtOneOptimumFromTheConfAndFromAKnockedOffStart) {
  const std::vector<Scan> conf = test::load_bunny_scans(kRing);
  RegistrationOptions options;
  options.global = GlobalMethod::Joint;

  std::vector<Scan> from_conf = conf;
  const RegistrationReport at_conf = register_scans(from_conf, options);
  std::vector<Scan> knocked = conf;
  knock_off(knocked);
  double off_before = 0;
  for (std::size_t s = 0; s < conf.size(); ++s)
    off_before = std::max(off_before, largest_offset(knocked[s].pose, conf[s].pose, conf[s].points));
  ASSERT_GT(off_before, 0.005);  // a real knock: over 5 mm somewhere
  register_scans(knocked, options);

  double apart = 0, turn = 0;
  for (std::size_t s = 0; s < conf.size(); ++s) {
    apart = std::max(apart, largest_offset(knocked[s].pose, from_conf[s].pose, conf[s].points));
    turn = std::max(turn, rotation_degrees(knocked[s].pose, from_conf[s].pose));
  }
  RecordProperty("apart_mm", std::to_string(apart * 1e3));
  EXPECT_LT(apart, 0.1 * at_conf.spacing);  // a tenth of the sample spacing
  EXPECT_LT(turn, 0.05);

  std::vector<double> before, after;
  for (const ScanAlignment& a : at_conf.scans) {
    before.push_back(a.residual_before);
    after.push_back(a.residual_after);
  }
  RecordProperty("residual_conf_mm", std::to_string(mean(before) * 1e3));
  RecordProperty("residual_joint_mm", std::to_string(mean(after) * 1e3));
  EXPECT_LT(mean(after), mean(before));
  EXPECT_TRUE(from_conf[0].pose.isApprox(conf[0].pose));  // the anchor stays
}

}  // namespace
}  // namespace powercrust::scan
