// SPDX-License-Identifier: GPL-3.0-or-later
#include "sharp_shapes.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace powercrust::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kCylinderRadius = 0.5;

void add_cube_edges(std::vector<Point>& out) {
  for (int axis = 0; axis < 3; ++axis)
    for (double u : {-1.0, 1.0})
      for (double v : {-1.0, 1.0})
        for (int k = 0; k <= 200; ++k) {
          Point p;
          p[axis] = -1 + 2.0 * k / 200;
          p[(axis + 1) % 3] = u;
          p[(axis + 2) % 3] = v;
          out.push_back(p);
        }
}

void add_circle(double z, std::vector<Point>& out) {
  for (int k = 0; k < 400; ++k) {
    const double t = 2 * kPi * k / 400;
    out.push_back({kCylinderRadius * std::cos(t), kCylinderRadius * std::sin(t), z});
  }
}

Point on_cube_face(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> face(0, 5);
  const int f = face(rng);
  Point p(u(rng), u(rng), u(rng));
  p[f % 3] = f < 3 ? 1 : -1;
  return p;
}

}  // namespace

SharpShape sampled_cube(std::size_t n, unsigned seed) {
  SharpShape s;
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < n; ++i) s.samples.push_back(on_cube_face(rng));
  add_cube_edges(s.edge_points);
  s.area = 24;
  return s;
}

SharpShape sampled_cylinder_on_cube(std::size_t n, unsigned seed) {
  SharpShape s;
  const double r = kCylinderRadius, side = 2 * kPi * r, cap = kPi * r * r;
  s.area = 24 + side;  // the cap replaces the disc the cylinder stands on
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  while (s.samples.size() < n) {
    const double pick = u(rng) * s.area;
    if (pick < side) {  // the cylinder's side, z in (1, 2)
      const double t = 2 * kPi * u(rng);
      s.samples.push_back({r * std::cos(t), r * std::sin(t), 1 + u(rng)});
    } else if (pick < side + cap) {  // its top disc
      const double rho = r * std::sqrt(u(rng)), t = 2 * kPi * u(rng);
      s.samples.push_back({rho * std::cos(t), rho * std::sin(t), 2});
    } else {  // the cube, less the disc under the cylinder
      const Point p = on_cube_face(rng);
      if (p.z() == 1 && p.x() * p.x() + p.y() * p.y() < r * r) continue;
      s.samples.push_back(p);
    }
  }
  add_cube_edges(s.edge_points);
  add_circle(1, s.edge_points);
  add_circle(2, s.edge_points);
  return s;
}

SharpShape sampled_plates(double half, std::size_t n, unsigned seed) {
  constexpr double kThickness = 0.04, kGap = 0.04;
  struct Box {
    Point lo, hi;
  };
  const Box boxes[] = {{{-half, -half, kGap / 2}, {half, half, kGap / 2 + kThickness}},
                       {{-half, -half, -kGap / 2 - kThickness}, {half, half, -kGap / 2}}};
  const double side[3] = {2 * half * kThickness, 2 * half * kThickness, 4 * half * half};  // per axis
  SharpShape s;
  s.area = 4 * (side[0] + side[1] + side[2]);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  while (s.samples.size() < n) {
    // A box, an axis by its faces' area, a side; then a point on that face.
    const Box& box = boxes[u(rng) < 0.5 ? 0 : 1];
    const double pick = u(rng) * (side[0] + side[1] + side[2]);
    const int axis = pick < side[0] ? 0 : pick < side[0] + side[1] ? 1 : 2;
    Point p;
    for (int k = 0; k < 3; ++k) p[k] = box.lo[k] + u(rng) * (box.hi[k] - box.lo[k]);
    p[axis] = u(rng) < 0.5 ? box.lo[axis] : box.hi[axis];
    s.samples.push_back(p);
  }
  return s;
}

namespace {
// Signed, negative inside.
double signed_distance_to_cube(const Point& p) {
  const Point q = p.cwiseAbs() - Point::Ones();
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}
}  // namespace

double distance_to_cube(const Point& p) { return std::abs(signed_distance_to_cube(p)); }

double distance_to_cylinder_on_cube(const Point& p) {
  const double radial = std::hypot(p.x(), p.y()) - 0.5, axial = std::abs(p.z() - 1.5) - 0.5;
  const double cylinder = std::hypot(std::max(radial, 0.0), std::max(axial, 0.0)) +
                          std::min(std::max(radial, axial), 0.0);
  return std::abs(std::min(signed_distance_to_cube(p), cylinder));
}

}  // namespace powercrust::test
