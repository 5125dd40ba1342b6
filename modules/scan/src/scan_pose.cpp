// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

Pose pose_from_conf(const Eigen::Vector3d& t, double qx, double qy, double qz, double qw) {
  Eigen::Quaterniond q(qw, qx, qy, qz);  // Eigen's constructor takes w first
  q.normalize();
  Pose pose = Pose::Identity();
  pose.linear() = q.conjugate().toRotationMatrix();
  pose.translation() = t;
  return pose;
}

std::vector<Point> transformed(const std::vector<Point>& points, const Pose& pose) {
  std::vector<Point> out;
  out.reserve(points.size());
  for (const Point& p : points) out.push_back(pose * p);
  return out;
}

}  // namespace powercrust::scan
