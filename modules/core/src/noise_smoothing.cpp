// SPDX-License-Identifier: GPL-3.0-or-later
#include <functional>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_smooth_point_set.h>

#include "internal/sample_denoising.h"

namespace powercrust::internal {

void smooth_samples(std::vector<Point>& samples, unsigned neighbors, unsigned rounds,
                    const std::function<void(double)>& fraction) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  // A degree-2 jet has six coefficients: fewer samples fit nothing.
  if (samples.size() <= std::max(neighbors, 6u)) return;
  std::vector<K::Point_3> points;
  points.reserve(samples.size());
  for (const Point& p : samples) points.emplace_back(p.x(), p.y(), p.z());
  for (unsigned round = 0; round < rounds; ++round) {
    const auto advance = [&](double f) {
      fraction((round + f) / rounds);
      return true;
    };
    CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(points, neighbors,
                                                      CGAL::parameters::callback(advance));
  }
  for (std::size_t i = 0; i < samples.size(); ++i)
    samples[i] = Point(points[i].x(), points[i].y(), points[i].z());
}

}  // namespace powercrust::internal
