// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include "powercrust/scan/matches.h"

namespace powercrust::scan {

// The rigid motion (in world coordinates) that best moves every match's
// source onto its target's tangent plane: one Gauss-Newton step of
// sum ((M s - t) . n)^2 with the rotation linearised (Chen & Medioni).
// Returns the identity when the matches do not fix all six degrees of
// freedom (fewer than six, or a plane-like overlap).
Pose point_to_plane_step(const std::vector<Match>& matches);

// The rigid motion of a linearised step: rotation by the vector omega
// (axis times angle) about `centre`, then translation by t.
Pose small_motion(const Eigen::Vector3d& omega, const Eigen::Vector3d& t, const Point& centre);

}  // namespace powercrust::scan
