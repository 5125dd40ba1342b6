// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The one parameter struct of the toolkit. The library, pcl::PowerCrust and
// both apps read these fields and nothing else; each field is documented here
// and only here. Names follow the paper (Amenta, Choi, Kolluri 2001, Fig. 17).

namespace powercrust {

struct Options {
  // §3.2: the eight box corners added to the samples bound every Voronoi
  // cell. The box is this many times the samples' bounding box (the paper
  // uses 5). Must be > 1.
  double box_scale = 5.0;

  // §5.2 / §8: two polar balls "intersect deeply" when -cos(alpha) exceeds
  // this value, where alpha is the angle between the balls' tangent planes
  // at their intersection circle, i.e. when
  //   (r1^2 + r2^2 - d^2) / (2 r1 r2) > deep_intersection_cos.
  // The paper's default alpha = arccos(-0.4) gives 0.4. Range [0, 1).
  double deep_intersection_cos = 0.4;

  // Crust vertices closer than this (relative to the samples' bounding-box
  // diagonal) along a crust edge are one vertex: rounding splits a point
  // where many polar balls meet into several power vertices. Range [0, 1e-3].
  double weld_tolerance = 1e-7;

  // Worker threads for the parallel phases; 0 = all hardware threads.
  unsigned threads = 0;
};

// Throws powercrust::Error naming the first field out of its range.
void validate(const Options& options);

}  // namespace powercrust
