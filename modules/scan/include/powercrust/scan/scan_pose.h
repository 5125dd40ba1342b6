// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <vector>

#include <Eigen/Geometry>

#include "powercrust/result.h"

namespace powercrust::scan {

using powercrust::Point;
// A rigid motion from a scan's own frame to the common (world) frame.
using Pose = Eigen::Isometry3d;

// The pose of a Stanford .conf `bmesh` line: translation t and a unit
// quaternion stored x y z w (w LAST). The file's convention, verified on the
// bunny, is p_world = R(q)^T p_scan + t: the scan is rotated by the CONJUGATE
// of q. Reading it as R(q) p + t looks right only for the identity and for
// 180-degree turns. The quaternion is normalised (the file rounds to 6 digits).
Pose pose_from_conf(const Eigen::Vector3d& t, double qx, double qy, double qz, double qw);

// The points moved by a pose.
std::vector<Point> transformed(const std::vector<Point>& points, const Pose& pose);

}  // namespace powercrust::scan
