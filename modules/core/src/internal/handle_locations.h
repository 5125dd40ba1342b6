// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstdint>
#include <vector>

#include "internal/power_diagram.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// The balls of the final power diagram: ball b is centre[b], radius[b],
// labels[b], with local sample spacing spacing[b] (0: unknown).
struct LabeledBalls {
  const std::vector<Point>& centers;
  const std::vector<double>& radii;
  const std::vector<double>& spacing;
  const std::vector<PoleLabel>& labels;
};

// Where each loop of the solid (bridges) and of its outside (tunnels) is
// thinnest: the essential classes of the first persistent homology of the
// union of same-label cells grown largest ball first, thinnest first. Sites
// name balls (HandleSite::pole is a ball index here).
std::vector<HandleSite> locate_handles(const PowerDiagram& diagram, const LabeledBalls& balls);

}  // namespace powercrust::internal
