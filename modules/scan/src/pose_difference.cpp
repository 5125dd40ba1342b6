// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/pose_difference.h"

#include <algorithm>
#include <cmath>

namespace powercrust::scan {

double rotation_degrees(const Pose& a, const Pose& b) {
  const Eigen::Matrix3d r = a.linear().transpose() * b.linear();
  const double c = std::clamp((r.trace() - 1) / 2, -1.0, 1.0);
  return std::acos(c) * 180 / M_PI;
}

double largest_offset(const Pose& a, const Pose& b, const std::vector<Point>& points,
                      std::size_t samples) {
  const std::size_t step = std::max<std::size_t>(1, points.size() / std::max<std::size_t>(samples, 1));
  double largest = 0;
  for (std::size_t i = 0; i < points.size(); i += step)
    largest = std::max(largest, (a * points[i] - b * points[i]).norm());
  return largest;
}

}  // namespace powercrust::scan
