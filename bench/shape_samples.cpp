// SPDX-License-Identifier: GPL-3.0-or-later
#include "shape_samples.h"

#include <cmath>
#include <random>

namespace powercrust::bench {

bool is_shape(const std::string& name) {
  return name == "ellipsoid" || name == "bumpy" || name == "torus";
}

std::vector<Point> sample_shape(const std::string& shape, std::size_t n) {
  std::vector<Point> pts;
  if (!is_shape(shape)) return pts;
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  pts.reserve(n);
  while (pts.size() < n) {
    if (shape == "torus") {
      const double a = 2 * M_PI * u(rng), b = 2 * M_PI * u(rng);
      if (u(rng) * 1.3 > 1 + 0.3 * std::cos(b)) continue;  // uniform by area
      pts.emplace_back((1 + 0.3 * std::cos(b)) * std::cos(a),
                       (1 + 0.3 * std::cos(b)) * std::sin(a), 0.3 * std::sin(b));
      continue;
    }
    const Point d = Point(g(rng), g(rng), g(rng)).normalized();
    if (shape == "ellipsoid")
      pts.push_back(d.cwiseProduct(Point(1, 0.7, 0.5)));
    else
      pts.push_back(d * (1 + 0.1 * std::sin(5 * d.x()) * std::sin(5 * d.y()) * std::sin(5 * d.z())));
  }
  return pts;
}

}  // namespace powercrust::bench
