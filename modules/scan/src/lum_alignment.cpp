// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/lum_alignment.h"

#include <pcl/registration/lum.h>

#include "powercrust/scan/overlap_graph.h"  // OverlapGraph

namespace powercrust::scan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

pcl::PointXYZ to_pcl(const Point& p) {
  return pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z()));
}

// The scan's samples where they are now. LUM then estimates small
// corrections around the identity: its Euler-angle poses would be singular
// near the scans' large turns (90 degrees about one axis) otherwise.
Cloud::Ptr world_cloud(const ScanGeometry& scans, std::size_t s) {
  Cloud::Ptr cloud(new Cloud);
  const ScanSurface& surface = scans.surfaces[s];
  cloud->reserve(surface.size());
  for (std::size_t i = 0; i < surface.size(); ++i) {
    cloud->push_back(to_pcl(scans.poses[s] * surface.point(i)));
  }
  return cloud;
}

// LUM minimises point-to-point distances. Pairing a sample with the nearest
// sample of the other scan would then also pull every pair together along
// the surface (the scans sample it at different places). So a sample is
// paired with its FOOT on the other scan's tangent plane, appended to that
// scan's cloud (it moves with that scan): the offset is purely along the
// normal, as in point-to-plane ICP. LUM's edge first -> second wants the
// query in `first`'s cloud and the match in `second`'s.
pcl::CorrespondencesPtr foot_correspondences(const ScanPair& pair, Cloud& first, Cloud& second) {
  pcl::CorrespondencesPtr out(new pcl::Correspondences);
  const auto foot = [](const Match& m) {
    return m.target + m.normal * m.normal.dot(m.source - m.target);
  };
  for (const Match& m : pair.forward) {
    out->emplace_back(int(m.source_index), int(second.size()),
                      float((m.source - foot(m)).squaredNorm()));
    second.push_back(to_pcl(foot(m)));
  }
  for (const Match& m : pair.backward) {
    out->emplace_back(int(first.size()), int(m.source_index),
                      float((m.source - foot(m)).squaredNorm()));
    first.push_back(to_pcl(foot(m)));
  }
  return out;
}

// LUM needs a connected graph (its normal equations are singular otherwise):
// keep the scans reachable from the anchor, the anchor first (LUM fixes
// vertex 0).
std::vector<std::size_t> reachable(std::size_t n, const std::vector<ScanPair>& pairs,
                                   std::size_t anchor) {
  OverlapGraph graph(n);
  for (const ScanPair& p : pairs)
    graph[p.first].push_back(p.second), graph[p.second].push_back(p.first);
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
  std::vector<Cloud::Ptr> clouds;
  for (std::size_t v = 0; v < scan_of.size(); ++v) {
    vertex_of[scan_of[v]] = int(v);
    clouds.push_back(world_cloud(scans, scan_of[v]));
  }
  // Correspondences first: they append the foot points to the clouds.
  std::vector<std::pair<std::pair<int, int>, pcl::CorrespondencesPtr>> edges;
  for (const ScanPair& p : pairs) {
    if (vertex_of[p.first] < 0 || p.forward.size() + p.backward.size() < 3) continue;
    const int a = vertex_of[p.first], b = vertex_of[p.second];
    edges.push_back(
        {{a, b}, foot_correspondences(p, *clouds[std::size_t(a)], *clouds[std::size_t(b)])});
  }
  pcl::registration::LUM<pcl::PointXYZ> lum;
  for (const Cloud::Ptr& cloud : clouds) lum.addPointCloud(cloud);
  for (const auto& [vertices, corrs] : edges)
    lum.setCorrespondences(vertices.first, vertices.second, corrs);
  lum.setMaxIterations(iterations);
  lum.compute();
  for (std::size_t v = 1; v < scan_of.size(); ++v)
    corrections[scan_of[v]] = Pose(lum.getTransformation(v).cast<double>().matrix());
  return corrections;
}

}  // namespace powercrust::scan
