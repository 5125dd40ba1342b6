// SPDX-License-Identifier: GPL-3.0-or-later
// Point-to-plane ICP on a synthetic surface with a known answer.
#include <cmath>

#include <gtest/gtest.h>

#include "powercrust/scan/icp.h"
#include "powercrust/scan/point_to_plane.h"

namespace powercrust::scan {
namespace {

// A bumpy patch z = f(x, y), sampled on a grid: curved in every direction,
// so a rigid motion is fully determined by it.
std::vector<Point> patch(double step, double offset) {
  std::vector<Point> out;
  for (double x = -0.05 + offset; x <= 0.05; x += step)
    for (double y = -0.05 + offset; y <= 0.05; y += step)
      out.emplace_back(x, y, 0.02 * std::sin(40 * x) * std::cos(30 * y) + 3 * x * x);
  return out;
}

TEST(PointToPlane, TooFewMatchesGiveIdentity) {
  EXPECT_TRUE(point_to_plane_step({}).isApprox(Pose::Identity()));
}

class Icp : public ::testing::TestWithParam<IcpMethod> {};

TEST_P(Icp, RecoversASmallMotion) {
  // Two samplings of the same patch, the second half a step off the first,
  // and placed 2 mm and 1.7 degrees away from where it belongs (identity).
  std::vector<ScanSurface> surfaces;
  surfaces.emplace_back(patch(0.001, 0));
  const std::vector<Point> other = patch(0.001, 0.0005);
  surfaces.emplace_back(other);
  const Pose off = Eigen::Translation3d(0.001, -0.0015, 0.001) *
                   Eigen::AngleAxisd(0.03, Point(1, 2, 3).normalized());
  std::vector<Pose> poses{Pose::Identity(), off};
  IcpSettings settings;
  settings.start_distance = 0.01;
  settings.end_distance = 0.003;
  settings.max_iterations = 50;
  settings.min_motion = 1e-6;
  settings.method = GetParam();
  const auto samples = even_subset(surfaces[1].size(), 2000);
  const IcpOutcome out = align_scan({surfaces, poses}, 1, samples, {0}, settings);
  EXPECT_GT(out.matches, 1000u);
  double worst = 0;
  for (std::size_t i = 0; i < other.size(); i += 17)
    worst = std::max(worst, (out.pose * other[i] - other[i]).norm());
  EXPECT_LT(worst, 1e-4) << "after " << out.iterations << " iterations";
}

INSTANTIATE_TEST_SUITE_P(OwnAndPcl, Icp, ::testing::Values(IcpMethod::Own, IcpMethod::Pcl),
                         [](const auto& info) {
                           return info.param == IcpMethod::Own ? "Own" : "Pcl";
                         });

}  // namespace
}  // namespace powercrust::scan
