// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/pose_search.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "powercrust/error.h"
#include "powercrust/scan/icp.h"
#include "powercrust/scan/pose_difference.h"
#include "scan_threads.h"

namespace powercrust::scan {
namespace {

struct Workspace {
  std::vector<ScanSurface> surfaces;
  std::vector<std::vector<std::size_t>> samples;
  std::vector<ScanFeatures> features;
  double spacing = 0, voxel = 0;
};

// Rounds a float RANSAC matrix back to a rotation.
Pose orthonormal(const Pose& pose) {
  Pose out = Pose::Identity();
  out.linear() = Eigen::Quaterniond(pose.linear()).normalized().toRotationMatrix();
  out.translation() = pose.translation();
  return out;
}

// A voxel that leaves about feature_points points of a typical scan: a
// scan of n samples at (nearest-neighbour) spacing s covers about 3 n s^2
// (measured on the bunny's scans: 40k samples, 0.52 mm, 2900 cells of 3.3 mm).
double feature_voxel(const std::vector<Scan>& scans, double spacing, std::size_t target) {
  std::vector<std::size_t> sizes;
  for (const Scan& s : scans) sizes.push_back(s.points.size());
  std::nth_element(sizes.begin(), sizes.begin() + sizes.size() / 2, sizes.end());
  const double n = double(sizes[sizes.size() / 2]);
  return spacing * std::max(2.0, std::sqrt(3 * n / double(std::max<std::size_t>(target, 1))));
}

void prepare(Workspace& w, const std::vector<Scan>& scans, const PoseSearchOptions& o,
             const StageProgress& progress, std::size_t total) {
  for (const Scan& scan : scans) {
    if (scan.points.size() < 3)
      throw powercrust::Error(scan.name + ": fewer than 3 points left to register");
    w.samples.push_back(even_subset(scan.points.size(), o.icp_samples));
  }
  const std::size_t n = scans.size();
  w.surfaces = make_each(n, o.threads, [&](std::size_t s) {
    return ScanSurface(scans[s].points, ScanSurface::kNormalNeighbours, scans[s].normals);
  });
  w.spacing = median_sample_spacing(w.surfaces);
  w.voxel = feature_voxel(scans, w.spacing, o.coarse.feature_points);
  w.features = make_each(n, o.threads, [&](std::size_t s) {
    return ScanFeatures(scans[s].points, w.voxel, o.coarse);
  });
  report(progress, Stage::PoseSearch, std::min(n, total - 1), total);
}

// ICP from the coarse guess, then how much the two scans overlap there.
bool verify(const Workspace& w, std::size_t source, std::size_t target, const Pose& guess,
            const PoseSearchOptions& o, PairEdge& edge) {
  std::vector<Pose> poses(w.surfaces.size(), Pose::Identity());
  poses[source] = guess;
  IcpSettings icp;
  icp.end_distance = o.overlap_gate * w.spacing;
  icp.start_distance = std::max(o.icp_start_gate * w.spacing, icp.end_distance);
  icp.max_iterations = o.icp_iterations;
  icp.min_motion = 0.01 * w.spacing;
  icp.method = o.icp_method;
  poses[source] = align_scan({w.surfaces, poses}, source, w.samples[source], {target}, icp).pose;
  const ScanGeometry at{w.surfaces, poses};
  const MatchRule rule{icp.end_distance, 0.5};
  const auto forward = find_matches(at, source, w.samples[source], {target}, rule);
  const auto backward = find_matches(at, target, w.samples[target], {source}, rule);
  const double f = double(forward.size()) / double(std::max<std::size_t>(w.samples[source].size(), 1));
  const double b = double(backward.size()) / double(std::max<std::size_t>(w.samples[target].size(), 1));
  edge = {source, target, poses[source], std::max(f, b), median_plane_distance(forward)};
  return edge.overlap >= o.min_overlap && edge.residual <= o.max_residual * w.spacing;
}

double turn_degrees(const Pose& pose) {
  return rotation_degrees(Pose::Identity(), pose);
}

using ScanPairs = std::vector<std::pair<std::size_t, std::size_t>>;

// Each pair (i, j): j coarse-aligned to i, then verified. The coarse step
// (RANSAC on std::rand, reseeded each call) runs one pair at a time and in
// order; the verifying ICP runs beside it. Kept pairs are added to `edges`
// in pair order; after each pair, `step` hears the pair's index.
std::vector<bool> try_pairs(const Workspace& w, const ScanPairs& pairs, const PoseSearchOptions& o,
                            const CoarseOptions& coarse, std::vector<PairEdge>& edges,
                            const std::function<void(std::size_t)>& step) {
  std::vector<bool> kept(pairs.size(), false);
  ordered_pipeline(
      pairs.size(), o.threads,
      [&](std::size_t k) {
        return coarse_align(w.features[pairs[k].second], w.features[pairs[k].first], w.voxel,
                            coarse);
      },
      [&](std::size_t k, const CoarseMatch& m) {
        PairEdge edge;
        const bool ok = m.found && verify(w, pairs[k].second, pairs[k].first,
                                          orthonormal(m.source_to_target), o, edge);
        return ok ? std::optional<PairEdge>(edge) : std::nullopt;
      },
      [&](std::size_t k, const std::optional<PairEdge>& edge) {
        if (edge) edges.push_back(*edge), kept[k] = true;
        if (step) step(k);
      });
  return kept;
}

// Every pair, coarse-aligned and verified; then, for the scans that no
// kept pair links to the anchor, their pairs again with more RANSAC samples.
std::vector<PairEdge> all_pairs(const Workspace& w, const PoseSearchOptions& o, std::size_t anchor,
                                const StageProgress& progress, std::size_t done,
                                std::size_t total, std::size_t& tried) {
  std::vector<PairEdge> edges;
  const std::size_t n = w.surfaces.size();
  ScanPairs pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
  tried += pairs.size();
  const std::vector<bool> kept = try_pairs(w, pairs, o, o.coarse, edges, [&](std::size_t) {
    report(progress, Stage::PoseSearch, std::min(++done, total - 1), total);  // done: at the end
  });
  const std::vector<bool> placed = spanning_pose_tree(n, edges, anchor).placed;
  ScanPairs again;
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (!kept[k] && (!placed[pairs[k].first] || !placed[pairs[k].second]))
      again.push_back(pairs[k]);
  CoarseOptions harder = o.coarse;
  harder.iterations = std::max(o.retry_iterations, o.coarse.iterations);
  tried += again.size();
  try_pairs(w, again, o, harder, edges, {});
  return edges;
}

// Turntable: neighbouring pairs only; the step found from the pair whose
// coarse match turns by the hinted angle with most inliers, then tried on
// every pair (a featureless pair still gets the turntable's step).
std::vector<PairEdge> turntable_pairs(const Workspace& w, const PoseSearchOptions& o,
                                      const StageProgress& progress, std::size_t done,
                                      std::size_t total, std::size_t& tried) {
  const std::size_t n = w.surfaces.size();
  std::vector<CoarseMatch> matches(n);
  const CoarseMatch* step = nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    if (n == 2 && i == 1) break;
    ++tried;
    matches[i] = coarse_align(w.features[next], w.features[i], w.voxel, o.coarse);
    const bool turns = matches[i].found &&
                       std::abs(turn_degrees(matches[i].source_to_target) - o.turntable_degrees) <=
                           o.step_tolerance;
    if (!turns) matches[i].found = false;
    if (turns && (!step || matches[i].inlier_fraction > step->inlier_fraction)) step = &matches[i];
    report(progress, Stage::PoseSearch, std::min(++done, total - 1), total);  // done: at the end
  }
  std::vector<PairEdge> edges;
  for (std::size_t i = 0; i < n && !(n == 2 && i == 1); ++i) {
    const std::size_t next = (i + 1) % n;
    PairEdge edge;
    bool ok = matches[i].found &&
              verify(w, next, i, orthonormal(matches[i].source_to_target), o, edge);
    if (!ok && step) ok = verify(w, next, i, orthonormal(step->source_to_target), o, edge);
    if (ok) edges.push_back(edge);
  }
  return edges;
}

}  // namespace

PoseSearchReport find_poses(std::vector<Scan>& scans, std::size_t anchor,
                            const PoseSearchOptions& o, const StageProgress& progress) {
  if (anchor >= scans.size()) throw powercrust::Error("anchor scan out of range");
  PoseSearchReport r;
  const std::size_t n = scans.size();
  const bool turntable = o.turntable_degrees > 0;
  const std::size_t pairs = turntable ? n : n * (n - 1) / 2;
  const std::size_t total = n + pairs;
  report(progress, Stage::PoseSearch, 0, total);
  Workspace w;
  prepare(w, scans, o, progress, total);
  r.spacing = w.spacing, r.voxel = w.voxel;
  r.edges = turntable ? turntable_pairs(w, o, progress, n, total, r.pairs_tried)
                      : all_pairs(w, o, anchor, progress, n, total, r.pairs_tried);
  r.tree = spanning_pose_tree(n, r.edges, anchor);
  const Pose frame = scans[anchor].initial_pose;  // the anchor stays where it was given
  for (std::size_t s = 0; s < n; ++s) {
    if (r.tree.placed[s])
      scans[s].pose = frame * r.tree.poses[s];
    else
      r.notes.push_back(scans[s].name + " overlaps no other scan: left out");
  }
  report(progress, Stage::PoseSearch, total, total);
  return r;
}

}  // namespace powercrust::scan
