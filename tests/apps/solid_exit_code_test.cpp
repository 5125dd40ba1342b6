// SPDX-License-Identifier: GPL-3.0-or-later
// The apps' exit code says whether the file written bounds a valid solid.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "run_summary.h"

namespace powercrust::app {
namespace {

// A tetrahedron's four faces, consistently oriented; `drop` of them left out.
SurfaceTopology tetrahedron(std::size_t drop = 0) {
  const std::uint32_t corners[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  Polygons faces;
  for (std::size_t f = 0; f + drop < 4; ++f) faces.add(corners[f], corners[f] + 3);
  return check_surface(faces, 4);
}

TEST(SolidExitCode, ZeroOnlyForAClosedSurfaceWithoutCrossings) {
  Statistics stats;
  EXPECT_EQ(solid_exit_code("test", tetrahedron(), stats), 0);
  EXPECT_EQ(solid_exit_code("test", tetrahedron(1), stats), 2);  // open
  stats.crust_self_intersections_left = 3;
  testing::internal::CaptureStderr();
  EXPECT_EQ(solid_exit_code("test", tetrahedron(), stats), 2);
  const std::string said = testing::internal::GetCapturedStderr();
  EXPECT_NE(said.find("test: the crust keeps 3 crossing"), std::string::npos) << said;
}

}  // namespace
}  // namespace powercrust::app
