// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/matches.h"

namespace powercrust::scan {

// Which code does the point-to-plane ICP: the project's own (icp.cpp) or
// PCL's IterativeClosestPointWithNormals with PCL's rejectors
// (pcl_icp.cpp). Both follow the same gate schedule. Measured side by side
// (bench/registration_compare, 2026-12-17, best of 3): the same residuals
// (bunny 0.1577 / 0.1570, Buddha 0.1892 / 0.1860 spacings, poses within
// 0.06 mm), the own one 1.36x (bunny) and 1.84x (Buddha) faster: it queries
// each neighbour's k-d tree, built once, where PCL needs one target cloud
// and tree per scan and round. Hence Own is the default.
enum class IcpMethod { Own, Pcl };

// Point-to-plane ICP with a shrinking match distance: it starts wide enough
// to catch a pose a few millimetres off and ends at the overlap distance,
// where only true overlap remains.
struct IcpSettings {
  double start_distance = 0;  // first match gate (world units)
  double end_distance = 0;    // final match gate
  int max_iterations = 30;
  // Converged when one step moves no sample more than this (world units).
  double min_motion = 0;
  double min_normal_cos = 0.5;
  IcpMethod method = IcpMethod::Own;
};

struct IcpOutcome {
  Pose pose;  // new pose of the aligned scan
  int iterations = 0;
  std::size_t matches = 0;  // in the last iteration
};

// Aligns scan `source` (its `samples`) to the scans `targets`, which stay
// where scans.poses puts them; starts from scans.poses[source]. Runs
// settings.method's implementation.
IcpOutcome align_scan(const ScanGeometry& scans, std::size_t source,
                      const std::vector<std::size_t>& samples,
                      const std::vector<std::size_t>& targets, const IcpSettings& settings);

// The PCL implementation (IcpMethod::Pcl), callable directly.
IcpOutcome align_scan_pcl(const ScanGeometry& scans, std::size_t source,
                          const std::vector<std::size_t>& samples,
                          const std::vector<std::size_t>& targets, const IcpSettings& settings);

}  // namespace powercrust::scan
