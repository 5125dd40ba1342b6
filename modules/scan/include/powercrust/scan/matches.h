// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/scan_surface.h"

namespace powercrust::scan {

// A sample of one scan paired with the nearest sample of the scans it is
// compared with, in world coordinates. The target's normal gives the plane
// for point-to-plane distances.
struct Match {
  Point source;
  Point target;
  Eigen::Vector3d normal;
  std::size_t source_index = 0;  // sample index in the source scan
  std::size_t target_scan = 0;
  std::size_t target_index = 0;

  double distance() const { return (source - target).norm(); }
  double plane_distance() const { return std::abs(normal.dot(source - target)); }
};

// The scans and where they currently are; poses[i] places surfaces[i].
struct ScanGeometry {
  const std::vector<ScanSurface>& surfaces;
  const std::vector<Pose>& poses;
};

struct MatchRule {
  double max_distance = 0;  // farther pairs are no overlap
  // |cos| of the angle between the two samples' normals must reach this:
  // rejects pairs across thin parts (an ear's front and back).
  double min_normal_cos = 0.5;
};

// For each listed sample of scan `source`, the nearest sample over the
// `targets` scans, kept when it passes `rule`.
std::vector<Match> find_matches(const ScanGeometry& scans, std::size_t source,
                                const std::vector<std::size_t>& samples,
                                const std::vector<std::size_t>& targets, const MatchRule& rule);

// Every `count`-th-ish sample of a scan, evenly spread over its index range
// (scan files store samples in range-image order, so this covers the scan).
std::vector<std::size_t> even_subset(std::size_t size, std::size_t count, std::size_t offset = 0);

// Median point-to-plane distance of the matches; NaN when there are none.
double median_plane_distance(const std::vector<Match>& matches);
double median_distance(const std::vector<Match>& matches);

}  // namespace powercrust::scan
