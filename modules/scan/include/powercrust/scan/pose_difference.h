// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// How far apart two poses of one scan are: the angle of the rotation
// between them, and how far they place the scan's own samples apart (a
// translation alone depends on where the frame's origin is; the samples do
// not).
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// Angle (degrees, 0..180) of a.linear()^T b.linear().
double rotation_degrees(const Pose& a, const Pose& b);

// The largest |a p - b p| over an even subset of `points` (up to `samples`).
double largest_offset(const Pose& a, const Pose& b, const std::vector<Point>& points,
                      std::size_t samples = 4000);

}  // namespace powercrust::scan
