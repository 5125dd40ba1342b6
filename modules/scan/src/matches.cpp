// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/matches.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace powercrust::scan {
namespace {

double median(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  auto mid = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), mid, values.end());
  return *mid;
}

}  // namespace

std::vector<Match> find_matches(const ScanGeometry& scans, std::size_t source,
                                const std::vector<std::size_t>& samples,
                                const std::vector<std::size_t>& targets, const MatchRule& rule) {
  // Queries move into each target's own frame, where its tree lives.
  std::vector<Pose> to_target;
  for (std::size_t t : targets) to_target.push_back(scans.poses[t].inverse() * scans.poses[source]);
  const ScanSurface& from = scans.surfaces[source];
  const double max_squared = rule.max_distance * rule.max_distance;
  std::vector<Match> matches;
  for (std::size_t i : samples) {
    double best = max_squared;
    std::size_t best_target = targets.size(), best_index = 0;
    for (std::size_t k = 0; k < targets.size(); ++k) {
      const auto hit =
          scans.surfaces[targets[k]].nearest(to_target[k] * from.point(i), std::sqrt(best));
      if (hit.found && hit.squared_distance < best)
        best = hit.squared_distance, best_target = k, best_index = hit.index;
    }
    if (best_target == targets.size()) continue;
    const std::size_t t = targets[best_target];
    const Eigen::Vector3d n = scans.poses[t].linear() * scans.surfaces[t].normal(best_index);
    const Eigen::Vector3d ns = scans.poses[source].linear() * from.normal(i);
    if (std::abs(n.dot(ns)) < rule.min_normal_cos) continue;
    matches.push_back({scans.poses[source] * from.point(i),
                       scans.poses[t] * scans.surfaces[t].point(best_index), n, i, t, best_index});
  }
  return matches;
}

std::vector<std::size_t> even_subset(std::size_t size, std::size_t count, std::size_t offset) {
  std::vector<std::size_t> out;
  if (size == 0 || count == 0) return out;
  const double step = std::max(1.0, double(size) / double(count));
  for (double x = double(offset % std::size_t(step)); x < double(size); x += step)
    out.push_back(static_cast<std::size_t>(x));
  return out;
}

double median_plane_distance(const std::vector<Match>& matches) {
  std::vector<double> d;
  d.reserve(matches.size());
  for (const Match& m : matches) d.push_back(m.plane_distance());
  return median(std::move(d));
}

double median_distance(const std::vector<Match>& matches) {
  std::vector<double> d;
  d.reserve(matches.size());
  for (const Match& m : matches) d.push_back(m.distance());
  return median(std::move(d));
}

}  // namespace powercrust::scan
