// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/point_to_plane.h"

#include <Eigen/Cholesky>

namespace powercrust::scan {
namespace {

Point centroid(const std::vector<Match>& matches) {
  Point c = Point::Zero();
  for (const Match& m : matches) c += m.source;
  return c / double(matches.size());
}

}  // namespace

Pose point_to_plane_step(const std::vector<Match>& matches) {
  if (matches.size() < 6) return Pose::Identity();
  // Rotating about the centroid keeps the normal equations well conditioned.
  const Point c = centroid(matches);
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for (const Match& m : matches) {
    const Eigen::Vector3d s = m.source - c;
    Eigen::Matrix<double, 6, 1> row;
    row << s.cross(m.normal), m.normal;  // d residual / d (omega, t)
    const double r = m.normal.dot(m.source - m.target);
    A += row * row.transpose();
    b -= row * r;
  }
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(A);
  // A near-singular system means the overlap slides freely in some direction.
  const double scale = A.diagonal().maxCoeff();
  if (solver.info() != Eigen::Success || solver.vectorD().minCoeff() <= 1e-9 * scale)
    return Pose::Identity();
  const Eigen::Matrix<double, 6, 1> x = solver.solve(b);
  return small_motion(x.head<3>(), x.tail<3>(), c);
}

Pose small_motion(const Eigen::Vector3d& omega, const Eigen::Vector3d& t, const Point& centre) {
  Pose step = Pose::Identity();
  if (omega.norm() > 0)
    step.linear() = Eigen::AngleAxisd(omega.norm(), omega.normalized()).toRotationMatrix();
  // Rotate about the centre, then translate: p -> R (p - c) + c + t.
  step.translation() = centre - step.linear() * centre + t;
  return step;
}

}  // namespace powercrust::scan
