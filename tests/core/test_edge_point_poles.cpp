// SPDX-License-Identifier: GPL-3.0-or-later
// The poles of the points the smoothing adds on sharp edges and corners
// (pole_choice.cpp): such a point's Voronoi cell is a wide wedge or cone on
// the side away from its neighbours, so the paper's second pole (the
// farthest vertex on the other side of the first) is often in that wedge
// too, and the skinnyness test then drops the small pole on the inside.
// Without an inner ball at the edge the crust cuts it off. On noisy sharp
// shapes with outliers, at the defaults, most added points must have an
// inner pole inside the solid (measured 76-88% on 6 seeds per shape; with
// the paper's choice alone 18-32%).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "powercrust/reconstruct.h"
#include "shapes.h"
#include "sharp_shapes.h"

namespace powercrust::test {
namespace {

struct SharpCase {
  const char* name;
  const char* test_name;  // gtest's: letters and digits only
  SharpShape (*sample)(std::size_t, unsigned);
  bool (*inside)(const Point&);
  unsigned seed;
};

bool inside_cube(const Point& p) { return p.cwiseAbs().maxCoeff() < 1; }

bool inside_cylinder_on_cube(const Point& p) {
  return inside_cube(p) || (p.z() >= 1 && p.z() < 2 && p.x() * p.x() + p.y() * p.y() < 0.25);
}

// Per sample, whether one of its poles is inner and inside the solid.
std::vector<char> inner_pole_inside(const Result& r, bool (*inside)(const Point&)) {
  std::vector<char> has(r.samples.size(), 0);
  for (std::size_t p = 0; p < r.poles.size(); ++p) {
    if (r.poles[p].label != PoleLabel::Inner || !inside(r.poles[p].center)) continue;
    for (Index k = r.pole_sample_offsets[p]; k < r.pole_sample_offsets[p + 1]; ++k)
      has[r.pole_samples[k]] = 1;
  }
  return has;
}

class EdgePointPoles : public testing::TestWithParam<SharpCase> {};

TEST_P(EdgePointPoles, AddedEdgePointsHaveAnInnerPoleInside) {
  const SharpCase c = GetParam();
  const SharpShape shape = c.sample(20000, c.seed);
  const double spacing = shape.spacing();
  const Result r =
      reconstruct(with_noise(shape.samples, 0.002 * bbox_diagonal(shape.samples), 0.01, c.seed + 1));
  std::vector<char> added(r.samples.size(), 1);  // no input point maps to it
  for (Index s : r.input_to_sample)
    if (s != kNoSample) added[s] = 0;
  const std::vector<char> has = inner_pole_inside(r, c.inside);
  std::size_t on_edges = 0, with_pole = 0;
  for (std::size_t s = 0; s < r.samples.size(); ++s) {
    if (!added[s]) continue;
    double to_edge = INFINITY;
    for (const Point& e : shape.edge_points) to_edge = std::min(to_edge, (e - r.samples[s]).norm());
    if (to_edge > 0.5 * spacing) continue;
    ++on_edges;
    with_pole += has[s];
  }
  std::printf("  %s 20k, noise 0.2%% + 1%% outliers: %zu points added within half a spacing of an "
              "edge, %zu (%.1f%%) with an inner pole inside\n",
              c.name, on_edges, with_pole, 100.0 * double(with_pole) / double(on_edges));
  ASSERT_GT(on_edges, 300u);
  EXPECT_GT(double(with_pole), 0.6 * double(on_edges));
}

INSTANTIATE_TEST_SUITE_P(
    NoisySharpShapes, EdgePointPoles,
    testing::Values(SharpCase{"cube", "Cube", sampled_cube, inside_cube, 73},
                    SharpCase{"cylinder on a cube", "CylinderOnCube", sampled_cylinder_on_cube,
                              inside_cylinder_on_cube, 79}),
    [](const testing::TestParamInfo<SharpCase>& info) { return std::string(info.param.test_name); });

}  // namespace
}  // namespace powercrust::test
