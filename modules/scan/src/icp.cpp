// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/icp.h"

#include <algorithm>
#include <cmath>

#include "powercrust/scan/point_to_plane.h"

namespace powercrust::scan {
namespace {

// How far the step moves the farthest matched sample: a unit-free stop test.
double largest_motion(const Pose& step, const std::vector<Match>& matches) {
  double worst = 0;
  for (const Match& m : matches) worst = std::max(worst, (step * m.source - m.source).norm());
  return worst;
}

}  // namespace

IcpOutcome align_scan(const ScanGeometry& scans, std::size_t source,
                      const std::vector<std::size_t>& samples,
                      const std::vector<std::size_t>& targets, const IcpSettings& settings) {
  if (settings.method == IcpMethod::Pcl)
    return align_scan_pcl(scans, source, samples, targets, settings);
  std::vector<Pose> poses = scans.poses;  // private copy: only `source` moves
  const ScanGeometry moving{scans.surfaces, poses};
  IcpOutcome out;
  double gate = settings.start_distance;
  while (out.iterations < settings.max_iterations) {
    ++out.iterations;
    const std::vector<Match> matches =
        find_matches(moving, source, samples, targets, {gate, settings.min_normal_cos});
    out.matches = matches.size();
    if (matches.size() < 6) break;  // no overlap left to align to
    const Pose step = point_to_plane_step(matches);
    poses[source] = step * poses[source];
    // Shrink the gate towards the typical match distance as the scan
    // closes in, and at least halve it once a gate has settled.
    double next = std::clamp(3 * median_distance(matches), settings.end_distance, gate);
    if (largest_motion(step, matches) < settings.min_motion) {
      if (gate <= settings.end_distance) break;
      next = std::max(settings.end_distance, std::min(next, gate / 2));
    }
    gate = next;
  }
  out.pose = poses[source];
  return out;
}

}  // namespace powercrust::scan
