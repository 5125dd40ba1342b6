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
// pairs towards the thin ones; hence Rounds is the default.
enum class GlobalMethod {
  None,    // pairwise ICP only
  Rounds,  // repeated Gauss-Seidel rounds of "each scan against all its neighbours"
  Lum,     // Lu & Milios over the pairs' correspondences (pcl LUM), repeated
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
  GlobalMethod global = GlobalMethod::Rounds;
  int global_rounds = 3;
  int lum_iterations = 5;  // LUM solves per round
  int normal_neighbours = 16;
  IcpMethod icp_method = IcpMethod::Own;  // see icp.h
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
  std::vector<ScanAlignment> scans;
  std::vector<std::string> notes;
  std::array<double, kStageCount> stage_seconds{};
};

// Refines scans[i].pose (all but the anchor) and measures the residuals
// before and after. Throws powercrust::Error on an empty scan list.
RegistrationReport register_scans(std::vector<Scan>& scans, const RegistrationOptions& options = {},
                                  const StageProgress& progress = {});

}  // namespace powercrust::scan
