// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/joint_alignment.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "powercrust/scan/point_to_plane.h"
#include "scan_threads.h"

namespace powercrust::scan {
namespace {

using Vector6 = Eigen::Matrix<double, 6, 1>;

// Which scans have unknowns: block[i] is scan i's block, or -1 (the anchor,
// and scans the anchor cannot reach, stay put).
std::vector<int> unknown_blocks(const OverlapGraph& graph, std::size_t anchor, int& count) {
  const std::vector<bool> reached = reachable(graph, anchor);
  std::vector<int> block(graph.size(), -1);
  count = 0;
  for (std::size_t i = 0; i < graph.size(); ++i)
    if (reached[i] && i != anchor) block[i] = count++;
  return block;
}

Point world_centroid(const ScanSurface& surface, const Pose& pose,
                     const std::vector<std::size_t>& samples) {
  Point c = Point::Zero();
  for (std::size_t i : samples) c += surface.point(i);
  return samples.empty() ? pose.translation() : Point(pose * (c / double(samples.size())));
}

// The normal equations of one iteration. Each scan's motion is a small
// rotation about its own centroid and a translation, so that the blocks are
// well conditioned wherever the frame's origin is. Matches are weighted by
// Cauchy's function of their plane distance (iteratively reweighted least
// squares): pairs at a scan's warped or noisy rim then pull little.
struct NormalEquations {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  double scale = 0;            // Cauchy scale; 0: plain least squares
  std::vector<Match> matches;  // all of them, for the next gate and scale

  explicit NormalEquations(int blocks)
      : A(Eigen::MatrixXd::Zero(6 * blocks, 6 * blocks)), b(Eigen::VectorXd::Zero(6 * blocks)) {}

  void add(const Match& m, int source_block, const Point& source_centre, int target_block,
           const Point& target_centre) {
    const double r = m.normal.dot(m.source - m.target);
    const double z = scale > 0 ? r / scale : 0;
    const double root_weight = 1 / std::sqrt(1 + z * z);
    Vector6 rows[2];
    rows[0] << (m.source - source_centre).cross(m.normal), m.normal;
    rows[1] << -(m.target - target_centre).cross(m.normal), -m.normal;
    const int blocks[2] = {source_block, target_block};
    for (int u = 0; u < 2; ++u) rows[u] *= root_weight;
    for (int u = 0; u < 2; ++u) {
      if (blocks[u] < 0) continue;
      b.segment<6>(6 * blocks[u]) -= rows[u] * (r * root_weight);
      for (int v = 0; v < 2; ++v)
        if (blocks[v] >= 0)
          A.block<6, 6>(6 * blocks[u], 6 * blocks[v]) += rows[u] * rows[v].transpose();
    }
    matches.push_back(m);
  }
};

// One Gauss-Newton step of all unknown poses against the matches found at
// `gate`; returns the equations (for the next gate and scale) and moves
// `poses`; `largest` is the farthest any sample moved.
NormalEquations joint_step(const std::vector<ScanSurface>& surfaces, std::vector<Pose>& poses,
                           const std::vector<std::vector<std::size_t>>& samples,
                           const OverlapGraph& graph, const std::vector<int>& block, int blocks,
                           double gate, double scale, double min_normal_cos, unsigned threads,
                           double& largest) {
  std::vector<Point> centre(surfaces.size());
  for (std::size_t i = 0; i < surfaces.size(); ++i)
    centre[i] = world_centroid(surfaces[i], poses[i], samples[i]);
  NormalEquations eq(blocks);
  eq.scale = scale;
  const ScanGeometry geometry{surfaces, poses};
  std::vector<std::vector<Match>> matches(surfaces.size());
  for_each_index(surfaces.size(), threads, [&](std::size_t s) {
    matches[s] = find_matches(geometry, s, samples[s], graph[s], {gate, min_normal_cos});
  });
  // Summed in scan order, whatever the thread count.
  for (std::size_t s = 0; s < surfaces.size(); ++s)
    for (const Match& m : matches[s])
      eq.add(m, block[s], centre[s], block[m.target_scan], centre[m.target_scan]);
  // A little damping: an overlap that slides freely in some direction (a
  // surface of revolution) then stays where it is in that direction.
  eq.A.diagonal().array() += 1e-9 * std::max(eq.A.diagonal().maxCoeff(), 1e-300);
  const Eigen::VectorXd x = eq.A.ldlt().solve(eq.b);
  largest = x.allFinite() ? 0 : -1;
  for (std::size_t s = 0; s < surfaces.size() && largest >= 0; ++s) {
    if (block[s] < 0) continue;
    const Pose motion =
        small_motion(x.segment<3>(6 * block[s]), x.segment<3>(6 * block[s] + 3), centre[s]);
    for (std::size_t i : samples[s]) {
      const Point p = poses[s] * surfaces[s].point(i);
      largest = std::max(largest, (motion * p - p).norm());
    }
    poses[s] = motion * poses[s];
  }
  return eq;
}

}  // namespace

JointOutcome joint_alignment(const std::vector<ScanSurface>& surfaces, std::vector<Pose> poses,
                             const std::vector<std::vector<std::size_t>>& samples,
                             const OverlapGraph& graph, const JointSettings& settings,
                             const std::function<void(int)>& step) {
  int blocks = 0;
  const std::vector<int> block = unknown_blocks(graph, settings.anchor, blocks);
  JointOutcome out;
  double gate = std::max(settings.start_distance, settings.end_distance);
  double scale = 0;  // the first step is plain least squares
  while (blocks > 0 && out.iterations < settings.max_iterations) {
    ++out.iterations;
    double largest = 0;
    const NormalEquations eq = joint_step(surfaces, poses, samples, graph, block, blocks, gate,
                                          scale, settings.min_normal_cos, settings.threads,
                                          largest);
    if (step) step(out.iterations);
    // A singular system, or no overlap left: keep the poses as they are.
    if (largest < 0 || eq.matches.empty()) break;
    // 1.4826 x the median absolute residual estimates its standard deviation.
    scale = 1.4826 * median_plane_distance(eq.matches);
    const double next = std::clamp(3 * median_distance(eq.matches), settings.end_distance, gate);
    if (largest < settings.min_motion) {
      if (gate <= settings.end_distance) break;
      gate = std::max(settings.end_distance, std::min(next, gate / 2));
    } else {
      gate = next;
    }
  }
  out.poses = std::move(poses);
  return out;
}

}  // namespace powercrust::scan
