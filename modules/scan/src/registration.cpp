// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/registration.h"

#include <algorithm>
#include <chrono>

#include "powercrust/scan/icp.h"
#include "powercrust/scan/joint_alignment.h"
#include "powercrust/scan/lum_alignment.h"
#include "powercrust/scan/overlap_graph.h"
#include "powercrust/error.h"
#include "scan_threads.h"

namespace powercrust::scan {
namespace {

// Everything the steps share: trees, poses, samples, who overlaps whom.
struct Workspace {
  std::vector<ScanSurface> surfaces;
  std::vector<Pose> poses;
  std::vector<std::vector<std::size_t>> icp_samples, residual_samples;
  OverlapGraph graph;
  std::vector<std::size_t> order;  // alignment order, anchor first
  IcpSettings icp;
  MatchRule overlap;  // what counts as overlap (and the final ICP gate)
  ScanGeometry geometry() const { return {surfaces, poses}; }
};

class StageTimer {
 public:
  explicit StageTimer(double& seconds) : seconds_(seconds) {}
  ~StageTimer() { seconds_ += std::chrono::duration<double>(Clock::now() - start_).count(); }

 private:
  using Clock = std::chrono::steady_clock;
  double& seconds_;
  Clock::time_point start_ = Clock::now();
};

void build_surfaces(Workspace& w, const std::vector<Scan>& scans, const RegistrationOptions& o,
                    const StageProgress& progress) {
  for (const Scan& scan : scans) {
    if (scan.points.size() < 3)
      throw powercrust::Error(scan.name + ": fewer than 3 points left to register");
    w.poses.push_back(scan.pose);
    const std::size_t n = scan.points.size();
    w.icp_samples.push_back(even_subset(n, o.icp_samples));
    // A different offset: the residual is not measured on the ICP's own samples.
    w.residual_samples.push_back(even_subset(n, o.residual_samples, 1));
  }
  w.surfaces = make_each(scans.size(), o.threads, [&](std::size_t s) {
    return ScanSurface(scans[s].points, o.normal_neighbours, scans[s].normals);
  });
  report(progress, Stage::Surfaces, scans.size(), scans.size());
}

void set_distances(Workspace& w, const RegistrationOptions& o, double spacing) {
  w.overlap = {o.overlap_gate * spacing, o.min_normal_cos};
  w.icp.end_distance = w.overlap.max_distance;
  w.icp.start_distance = std::max(o.start_gate * spacing, w.icp.end_distance);
  w.icp.max_iterations = o.icp_iterations;
  w.icp.min_motion = 0.01 * spacing;  // a hundredth of the spacing: settled
  w.icp.min_normal_cos = o.min_normal_cos;
  w.icp.method = o.icp_method;
}

void measure(const Workspace& w, std::vector<ScanAlignment>& out, bool before, unsigned threads) {
  for_each_index(w.surfaces.size(), threads, [&](std::size_t s) {
    const auto& samples = w.residual_samples[s];
    const auto matches = w.graph[s].empty()
                             ? std::vector<Match>{}
                             : find_matches(w.geometry(), s, samples, w.graph[s], w.overlap);
    const double residual = median_plane_distance(matches);
    const double fraction = samples.empty() ? 0 : double(matches.size()) / double(samples.size());
    (before ? out[s].residual_before : out[s].residual_after) = residual;
    (before ? out[s].overlap_before : out[s].overlap_after) = fraction;
  });
}

// One Gauss-Seidel sweep: each scan (not the anchor) against its neighbours
// where they are now. Returns the largest sample motion.
double icp_sweep(Workspace& w, const StageProgress& progress, Stage stage) {
  double largest = 0;
  for (std::size_t k = 1; k < w.order.size(); ++k) {
    const std::size_t s = w.order[k];
    if (!w.graph[s].empty()) {
      const Pose before = w.poses[s];
      w.poses[s] = align_scan(w.geometry(), s, w.icp_samples[s], w.graph[s], w.icp).pose;
      for (std::size_t i : w.icp_samples[s])
        largest = std::max(
            largest,
            (w.poses[s] * w.surfaces[s].point(i) - before * w.surfaces[s].point(i)).norm());
    }
    if (stage == Stage::Pairwise) report(progress, stage, k, w.order.size() - 1);
  }
  return largest;
}

// The point pairs of every overlapping pair of scans (both directions in one
// edge: LUM wants one edge per pair), where the scans are now.
std::vector<ScanPair> overlap_pairs(const Workspace& w) {
  std::vector<ScanPair> pairs;
  for (std::size_t i = 0; i < w.surfaces.size(); ++i) {
    for (std::size_t j : w.graph[i]) {
      if (j < i) continue;
      pairs.push_back({i, j, find_matches(w.geometry(), i, w.icp_samples[i], {j}, w.overlap),
                       find_matches(w.geometry(), j, w.icp_samples[j], {i}, w.overlap)});
    }
  }
  return pairs;
}

void lum_rounds(Workspace& w, const RegistrationOptions& o, const StageProgress& progress,
                std::size_t anchor) {
  for (int round = 1; round <= o.global_rounds; ++round) {
    const auto corrections =
        lum_corrections(w.geometry(), overlap_pairs(w), anchor, o.lum_iterations);
    for (std::size_t s = 0; s < w.poses.size(); ++s) w.poses[s] = corrections[s] * w.poses[s];
    report(progress, Stage::Global, std::size_t(round), std::size_t(o.global_rounds));
  }
}

void sweep_rounds(Workspace& w, const RegistrationOptions& o, const StageProgress& progress) {
  for (int round = 1; round <= o.global_rounds; ++round) {
    const bool settled = icp_sweep(w, progress, Stage::Global) < w.icp.min_motion;
    // Settled: further rounds would change nothing, so the stage is done.
    report(progress, Stage::Global, settled ? std::size_t(o.global_rounds) : std::size_t(round),
           std::size_t(o.global_rounds));
    if (settled) break;
  }
}

void joint_global(Workspace& w, const RegistrationOptions& o, const StageProgress& progress) {
  JointSettings settings;
  settings.anchor = o.anchor;
  settings.max_iterations = o.joint_iterations;
  settings.start_distance = w.icp.end_distance;
  settings.end_distance = w.icp.end_distance;
  settings.min_normal_cos = o.min_normal_cos;
  settings.min_motion = w.icp.min_motion;
  settings.threads = o.threads;
  const auto step = [&](int iteration) {
    report(progress, Stage::Global, std::size_t(iteration), std::size_t(o.joint_iterations));
  };
  w.poses = joint_alignment(w.surfaces, w.poses, w.icp_samples, w.graph, settings, step).poses;
  report(progress, Stage::Global, std::size_t(o.joint_iterations), std::size_t(o.joint_iterations));
}

double largest_motion(const Workspace& w, const Scan& scan, std::size_t s) {
  double largest = 0;
  for (std::size_t i : w.residual_samples[s])
    largest = std::max(largest, (w.poses[s] * scan.points[i] - scan.pose * scan.points[i]).norm());
  return largest;
}

void refine(Workspace& w, const RegistrationOptions& o, const StageProgress& progress,
            RegistrationReport& r) {
  {
    StageTimer timer(r.stage_seconds[int(Stage::Pairwise)]);
    report(progress, Stage::Pairwise, 0, w.order.size() - 1);
    icp_sweep(w, progress, Stage::Pairwise);
  }
  const GlobalMethod method = o.global == GlobalMethod::Auto ? GlobalMethod::Joint : o.global;
  if (method == GlobalMethod::None) return;
  if (method != GlobalMethod::Joint && o.global_rounds < 1) return;
  r.global = method;
  StageTimer timer(r.stage_seconds[int(Stage::Global)]);
  const int steps = r.global == GlobalMethod::Joint ? o.joint_iterations : o.global_rounds;
  report(progress, Stage::Global, 0, std::size_t(steps));
  if (r.global == GlobalMethod::Lum) lum_rounds(w, o, progress, o.anchor);
  if (r.global == GlobalMethod::Rounds) sweep_rounds(w, o, progress);
  if (r.global == GlobalMethod::Joint) joint_global(w, o, progress);
}

// Trees, normals, the sample spacing and the distances derived from it, and
// which scans overlap.
void prepare(Workspace& w, const std::vector<Scan>& scans, const RegistrationOptions& o,
             const StageProgress& progress, RegistrationReport& r) {
  StageTimer timer(r.stage_seconds[int(Stage::Surfaces)]);
  report(progress, Stage::Surfaces, 0, scans.size());
  build_surfaces(w, scans, o, progress);
  for (const ScanSurface& s : w.surfaces) {
    r.normals_fitted += s.fitted_normals();
    r.normals_given += s.size() - s.fitted_normals();
  }
  r.spacing = median_sample_spacing(w.surfaces);
  set_distances(w, o, r.spacing);
  const MatchRule near{o.neighbour_gate * r.spacing, o.min_normal_cos};
  w.graph = find_overlaps(w.geometry(), w.icp_samples, near, o.min_overlap, o.threads);
  w.order = breadth_first_order(w.graph, o.anchor);
}

void timed_measure(const Workspace& w, RegistrationReport& r, Stage stage, unsigned threads,
                   const StageProgress& progress) {
  StageTimer timer(r.stage_seconds[int(stage)]);
  report(progress, stage, 0, 1);
  measure(w, r.scans, stage == Stage::ResidualsBefore, threads);
  report(progress, stage, 1, 1);
}

}  // namespace

const char* global_method_name(GlobalMethod method) {
  switch (method) {
    case GlobalMethod::Auto: return "auto";
    case GlobalMethod::None: return "none";
    case GlobalMethod::Rounds: return "rounds";
    case GlobalMethod::Lum: return "lum";
    case GlobalMethod::Joint: return "joint";
  }
  return "none";
}

RegistrationReport register_scans(std::vector<Scan>& scans, const RegistrationOptions& o,
                                  const StageProgress& progress) {
  if (scans.empty()) throw powercrust::Error("no scans to register");
  if (o.anchor >= scans.size()) throw powercrust::Error("anchor scan out of range");
  RegistrationReport r;
  r.scans.resize(scans.size());
  Workspace w;
  prepare(w, scans, o, progress, r);
  timed_measure(w, r, Stage::ResidualsBefore, o.threads, progress);
  const bool refined = o.refine && scans.size() > 1;
  if (refined) refine(w, o, progress, r);
  if (refined) timed_measure(w, r, Stage::ResidualsAfter, o.threads, progress);
  const std::vector<bool> reached = reachable(w.graph, o.anchor);
  for (std::size_t s = 0; s < scans.size(); ++s) {
    ScanAlignment& a = r.scans[s];
    if (!refined) a.residual_after = a.residual_before, a.overlap_after = a.overlap_before;
    a.neighbours = w.graph[s];
    a.reached = reached[s];
    a.moved = largest_motion(w, scans[s], s);
    scans[s].pose = w.poses[s];
  }
  return r;
}

}  // namespace powercrust::scan
