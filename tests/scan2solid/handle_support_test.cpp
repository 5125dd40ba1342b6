// SPDX-License-Identifier: GPL-3.0-or-later
// handle_support counts, per handle site, the points of each scan near the
// site's ball, with each scan at its pose.
#include <gtest/gtest.h>

#include "powercrust/scan/handle_support.h"

namespace powercrust::scan {
namespace {

// n points on a circle of radius `radius` about the z axis, in z = 0.
std::vector<Point> ring(std::size_t n, double radius) {
  std::vector<Point> out;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 6.283185307179586 * static_cast<double>(i) / static_cast<double>(n);
    out.emplace_back(radius * std::cos(a), radius * std::sin(a), 0.0);
  }
  return out;
}

HandleSite site_at(const Point& c, double radius) {
  HandleSite s;
  s.center = c;
  s.radius = radius;
  return s;
}

TEST(HandleSupport, CountsEachScansPointsNearTheBallAtItsPose) {
  Scan near;  // a ring of 40 points of radius 1 around the site
  near.points = ring(40, 1.0);
  Scan moved = near;  // the same ring in its frame, posed 10 units away
  moved.pose.translation() = Point(10, 0, 0);
  Scan half;  // 20 points in reach (radius 1.5 < 2), 20 not (radius 3)
  half.points = ring(20, 1.5);
  for (const Point& p : ring(20, 3.0)) half.points.push_back(p);
  const std::vector<Scan> scans{near, moved, half};
  const auto support = handle_support({site_at(Point::Zero(), 1.0)}, scans);
  ASSERT_EQ(support.size(), 1u);
  const HandleSupport& h = support[0];
  ASSERT_EQ(h.scans.size(), 2u);  // the moved scan is out of reach
  EXPECT_EQ(h.scans[0].scan, 0u);
  EXPECT_EQ(h.scans[0].points, 40u);
  EXPECT_EQ(h.scans[1].scan, 2u);
  EXPECT_EQ(h.scans[1].points, 20u);
  EXPECT_EQ(h.points, 60u);
  // A site at the moved scan sees it there; a skipped scan counts for nothing.
  const auto there = handle_support({site_at(Point(10, 0, 0), 1.0)}, scans, {false, true, false});
  EXPECT_TRUE(there[0].scans.empty());
  EXPECT_EQ(handle_support({site_at(Point(10, 0, 0), 1.0)}, scans)[0].points, 40u);
}

TEST(HandleSupport, NoSitesNoWork) {
  EXPECT_TRUE(handle_support({}, std::vector<Scan>(2)).empty());
}

}  // namespace
}  // namespace powercrust::scan
