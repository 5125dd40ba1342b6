// SPDX-License-Identifier: GPL-3.0-or-later
#include "lum_alignment.h"

#include <pcl/registration/lum.h>

#include "overlap_graph.h"  // OverlapGraph

namespace scan2solid {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// The scan's samples where they are now. LUM then estimates small
// corrections around the identity: its Euler-angle poses would be singular
// near the scans' large turns (90 degrees about one axis) otherwise.
Cloud::Ptr world_cloud(const ScanGeometry& scans, std::size_t s) {
  Cloud::Ptr cloud(new Cloud);
  const ScanSurface& surface = scans.surfaces[s];
  cloud->reserve(surface.size());
  for (std::size_t i = 0; i < surface.size(); ++i) {
    const Point p = scans.poses[s] * surface.point(i);
    cloud->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  }
  return cloud;
}

pcl::CorrespondencesPtr correspondences(const ScanPair& pair) {
  pcl::CorrespondencesPtr out(new pcl::Correspondences);
  for (const Match& m : pair.matches)
    out->emplace_back(int(m.source_index), int(m.target_index), float((m.source - m.target).squaredNorm()));
  return out;
}

// LUM needs a connected graph (its normal equations are singular otherwise):
// keep the scans reachable from the anchor, the anchor first (LUM fixes
// vertex 0).
std::vector<std::size_t> reachable(std::size_t n, const std::vector<ScanPair>& pairs, std::size_t anchor) {
  OverlapGraph graph(n);
  for (const ScanPair& p : pairs) graph[p.source].push_back(p.target), graph[p.target].push_back(p.source);
  std::vector<std::size_t> out;
  std::vector<bool> seen(n, false);
  out.push_back(anchor), seen[anchor] = true;
  for (std::size_t k = 0; k < out.size(); ++k)
    for (std::size_t t : graph[out[k]])
      if (!seen[t]) seen[t] = true, out.push_back(t);
  return out;
}

}  // namespace

std::vector<Pose> lum_corrections(const ScanGeometry& scans, const std::vector<ScanPair>& pairs,
                                  std::size_t anchor, int iterations) {
  const std::size_t n = scans.surfaces.size();
  std::vector<Pose> corrections(n, Pose::Identity());
  const std::vector<std::size_t> scan_of = reachable(n, pairs, anchor);
  if (scan_of.size() < 2) return corrections;
  std::vector<int> vertex_of(n, -1);
  pcl::registration::LUM<pcl::PointXYZ> lum;
  for (std::size_t v = 0; v < scan_of.size(); ++v) {
    vertex_of[scan_of[v]] = int(v);
    lum.addPointCloud(world_cloud(scans, scan_of[v]));
  }
  for (const ScanPair& p : pairs)
    if (vertex_of[p.source] >= 0 && p.matches.size() >= 3)
      lum.setCorrespondences(vertex_of[p.source], vertex_of[p.target], correspondences(p));
  lum.setMaxIterations(iterations);
  lum.compute();
  for (std::size_t v = 1; v < scan_of.size(); ++v)
    corrections[scan_of[v]] = Pose(lum.getTransformation(v).cast<double>().matrix());
  return corrections;
}

}  // namespace scan2solid
