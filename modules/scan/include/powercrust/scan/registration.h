// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "powercrust/scan/icp.h"
#include "powercrust/scan/scan.h"
#include "powercrust/scan/scan_surface.h"
#include "powercrust/scan/stage.h"

namespace powercrust::scan {

// How the pairwise results are made consistent, so that errors do not pile
// up around the ring of scans. Measured on the 10 bunny scans (RMS
// point-to-plane distance over all overlaps; conf poses 0.166 mm): pairwise
// only 0.159, Rounds 0.157, Lum 0.171 mm. PCL's LUM weighs every scan pair
// alike whatever its overlap (its edge information is M'M over the summed,
// not the mean, squared error) and fits points, not planes, so it pulls good
// pairs towards the thin ones.
//
// Rounds and Joint, measured from the conf poses (median point-to-plane
// residual per scan, mean over the scans; bench/registration_compare,
// 2026-12-18):
//   bunny, 10 scans:   conf 0.0890 mm, Rounds 0.0877, Joint 0.0846;
//   Buddha, 15 scans:  conf 0.0649 mm, Rounds 0.0687, Joint 0.0438.
// Joint is the optimum of one objective: from the Buddha's conf and from
// poses found without it, it ends within 0.011 mm. Rounds is not (each ICP
// minimises its own scan's distances, a game rather than a descent) and
// drifts: on the Buddha 0.61 mm from the conf after 3 rounds, 1.99 mm after
// 10, 11 mm after 40, the residuals rising. Hence Joint for given poses too
// (2026-12-24, same run: Buddha residual per scan 37-55 um against rounds'
// 59-74, solid in 24 s against 30 s; bunny the same 9.3 s, every scan's
// residual at or below rounds'), though its optimum lies 1.96 mm from the
// Buddha's conf, which Stanford aligned together with other scan groups.
enum class GlobalMethod {
  Auto,    // the default: Joint
  None,    // pairwise ICP only
  Rounds,  // repeated Gauss-Seidel rounds of "each scan against all its neighbours"
  Lum,     // Lu & Milios over the pairs' correspondences (pcl LUM), repeated
  Joint,   // all poses at once, one point-to-plane problem (joint_alignment.h)
};

// Distances are multiples of the scans' measured sample spacing, so the
// defaults hold for any unit and scanner resolution.
struct RegistrationOptions {
  bool refine = true;                   // false: only measure the residuals
  std::size_t anchor = 0;               // this scan keeps its pose
  int icp_iterations = 30;              // per ICP run
  std::size_t icp_samples = 2000;       // samples per scan that ICP moves
  std::size_t residual_samples = 6000;  // samples per scan for the residuals
  double start_gate = 16;               // first ICP match distance, x spacing
  double overlap_gate = 4;              // overlap / final match distance, x spacing
  // Two scans are neighbours when this fraction of one's samples lies within
  // neighbour_gate x spacing of the other (wider than overlap_gate, so that
  // a scan a few millimetres off still finds its neighbours).
  double neighbour_gate = 8;
  double min_overlap = 0.1;
  double min_normal_cos = 0.5;  // matched normals within 60 degrees
  GlobalMethod global = GlobalMethod::Auto;  // Auto is Joint
  int global_rounds = 3;
  int lum_iterations = 5;  // LUM solves per round
  int joint_iterations = 50;  // Joint: at most this many solves
  int normal_neighbours = 16;
  IcpMethod icp_method = IcpMethod::Own;  // see icp.h
  // Worker threads for the trees, the overlaps, the residuals and the
  // global step's matching (0: all cores). The pairwise ICP sweep is
  // Gauss-Seidel, one scan after the other. Same poses for any count.
  unsigned threads = 0;
};

struct ScanAlignment {
  std::vector<std::size_t> neighbours;
  // Linked to the anchor through overlapping scans. A scan that is not has
  // nothing to align to: its pose is a guess, so the pipeline leaves it out.
  bool reached = true;
  // Median point-to-plane distance of the scan's samples to the nearest
  // neighbour-scan sample, over the overlap (world units; NaN: no overlap).
  double residual_before = 0, residual_after = 0;
  double overlap_before = 0, overlap_after = 0;  // fraction of samples matched
  double moved = 0;  // largest displacement of a sample by the refinement
};

struct RegistrationReport {
  double spacing = 0;  // median nearest-neighbour spacing within a scan
  GlobalMethod global = GlobalMethod::None;  // the global step that ran
  std::size_t normals_given = 0;   // normals read with the samples (file, range grid)
  std::size_t normals_fitted = 0;  // and fitted by PCA (scan_surface.h)
  std::vector<ScanAlignment> scans;
  std::vector<std::string> notes;
  std::array<double, kStageCount> stage_seconds{};
};

// "joint", "rounds", "lum", "none" (Auto: "auto").
const char* global_method_name(GlobalMethod method);

// Refines scans[i].pose (all but the anchor) and measures the residuals
// before and after. Throws powercrust::Error on an empty scan list.
RegistrationReport register_scans(std::vector<Scan>& scans, const RegistrationOptions& options = {},
                                  const StageProgress& progress = {});

}  // namespace powercrust::scan
