// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <functional>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_smooth_point_set.h>

#include "internal/sample_denoising.h"
#include "internal/stoppable_callback.h"

namespace powercrust::internal {

double smooth_samples(std::vector<Point>& samples, unsigned neighbors, unsigned rounds,
                    const std::function<void(double)>& fraction) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  // A degree-2 jet has six coefficients: fewer samples fit nothing.
  if (samples.size() <= std::max(neighbors, 6u)) return 0.0;
  std::vector<K::Point_3> points;
  points.reserve(samples.size());
  for (const Point& p : samples) points.emplace_back(p.x(), p.y(), p.z());
  StoppableCallback callback(fraction);
  for (unsigned round = 0; round < rounds && !callback.stopped(); ++round)
    CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(
        points, neighbors,
        CGAL::parameters::callback(callback.span(double(round) / rounds,
                                                 double(round + 1) / rounds)));
  callback.rethrow_if_stopped();
  double shift = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Point moved(points[i].x(), points[i].y(), points[i].z());
    shift += (moved - samples[i]).norm();
    samples[i] = moved;
  }
  return shift / double(samples.size());
}

}  // namespace powercrust::internal
