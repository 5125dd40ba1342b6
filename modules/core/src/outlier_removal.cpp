// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdint>
#include <utility>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/property_map.h>
#include <CGAL/remove_outliers.h>

#include "internal/sample_denoising.h"
#include "internal/stoppable_callback.h"

namespace powercrust::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using IndexedPoint = std::pair<K::Point_3, Index>;

// Enough neighbours that a sample on a surface sees a disc around it, few
// enough that a cluster of a handful of outliers still looks sparse.
constexpr unsigned kOutlierNeighbors = 24;

}  // namespace

std::vector<std::uint8_t> find_outlier_samples(const std::vector<Point>& samples, double factor,
                                               const std::function<void(double)>& fraction) {
  std::vector<std::uint8_t> outlier(samples.size(), 0);
  if (samples.size() <= kOutlierNeighbors) return outlier;
  std::vector<IndexedPoint> points;
  points.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i)
    points.emplace_back(K::Point_3(samples[i].x(), samples[i].y(), samples[i].z()), Index(i));
  const auto point_map = CGAL::First_of_pair_property_map<IndexedPoint>();
  StoppableCallback callback(fraction);
  const double spacing = CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(
      points, kOutlierNeighbors,
      CGAL::parameters::point_map(point_map).callback(callback.span(0.0, 0.5)));
  callback.rethrow_if_stopped();
  // threshold_percent 100: the distance alone decides, not a quota.
  const auto first = CGAL::remove_outliers<CGAL::Parallel_if_available_tag>(
      points, kOutlierNeighbors,
      CGAL::parameters::point_map(point_map)
          .threshold_percent(100.0)
          .threshold_distance(factor * spacing)
          .callback(callback.span(0.5, 1.0)));
  callback.rethrow_if_stopped();
  for (auto it = first; it != points.end(); ++it) outlier[it->second] = 1;
  return outlier;
}

}  // namespace powercrust::internal
