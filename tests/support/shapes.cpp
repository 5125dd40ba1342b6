// SPDX-License-Identifier: GPL-3.0-or-later
#include "shapes.h"

#include <cmath>

#include <Eigen/Geometry>

namespace powercrust::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Keeps a candidate with probability proportional to the density wanted at
// its x coordinate (10:1 over [-xmax, xmax]).
bool keep_for_density(const Point& p, double xmax, Density d, std::mt19937& rng) {
  if (d == Density::Uniform) return true;
  const double t = std::clamp((p.x() + xmax) / (2 * xmax), 0.0, 1.0);
  return std::uniform_real_distribution<double>(0, 1)(rng) < 0.1 + 0.9 * t;
}

Point random_direction(std::mt19937& rng) {
  std::normal_distribution<double> g;
  Point d;
  do d = Point(g(rng), g(rng), g(rng));
  while (d.norm() < 1e-9);
  return d.normalized();
}

// A surface r = radius(direction) around the origin, sampled by area: a
// direction is accepted with the ratio of the surface's area element there
// to an upper bound of it.
template <class Radius>
std::vector<Point> sample_radial(std::size_t n, Density density, unsigned seed, Radius radius,
                                 double area_bound, double xmax) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> out;
  while (out.size() < n) {
    const Point d = random_direction(rng);
    const double area = radius.area_element(d);
    if (u(rng) * area_bound > area) continue;
    const Point p = radius.point(d);
    if (keep_for_density(p, xmax, density, rng)) out.push_back(p);
  }
  return out;
}

struct UnitSphere {
  Point point(const Point& d) const { return d; }
  double area_element(const Point&) const { return 1; }
};

// x = (a u, b v, c w) for a unit direction (u, v, w): the area element of
// this map relative to the sphere's is |(u/a, v/b, w/c)| a b c.
struct EllipsoidMap {
  Eigen::Vector3d axes{1.0, 0.7, 0.5};
  Point point(const Point& d) const { return d.cwiseProduct(axes); }
  double area_element(const Point& d) const {
    return d.cwiseQuotient(axes).norm() * axes.prod();
  }
};

struct Bumps {
  std::vector<Point> centres;
  Bumps() {
    const double t = (1 + std::sqrt(5.0)) / 2;
    for (double a : {-1.0, 1.0})
      for (double b : {-t, t}) {
        centres.push_back(Point(0, a, b).normalized());
        centres.push_back(Point(a, b, 0).normalized());
        centres.push_back(Point(b, 0, a).normalized());
      }
  }
  double radius(const Point& d) const {
    double r = 1;
    for (const Point& c : centres) r += 0.15 * std::exp(-(1 - d.dot(c)) / 0.08);
    return r;
  }
  Point point(const Point& d) const { return d * radius(d); }
  // Area element by finite differences of the radial map.
  double area_element(const Point& d) const {
    const Point a = (std::abs(d.x()) < 0.9 ? Point::UnitX() : Point::UnitY()).cross(d).normalized();
    const Point b = d.cross(a);
    const double h = 1e-5;
    const Point pa = (point((d + h * a).normalized()) - point((d - h * a).normalized())) / (2 * h);
    const Point pb = (point((d + h * b).normalized()) - point((d - h * b).normalized())) / (2 * h);
    return pa.cross(pb).norm();
  }
};

template <class Map>
TriangleMesh radial_reference(const Map& map, int rows, int cols) {
  TriangleMesh m;
  auto at = [&](int i, int j) -> Index {
    if (i == 0) return 0;
    if (i == rows) return 1;
    return 2 + Index((i - 1) * cols + (j % cols));
  };
  m.vertices.push_back(map.point(Point(0, 0, 1)));
  m.vertices.push_back(map.point(Point(0, 0, -1)));
  for (int i = 1; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double th = kPi * i / rows, ph = 2 * kPi * j / cols;
      m.vertices.push_back(map.point(Point(std::sin(th) * std::cos(ph),
                                           std::sin(th) * std::sin(ph), std::cos(th))));
    }
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const Index a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i > 0) m.triangles.push_back({a, b, d});
      if (i + 1 < rows) m.triangles.push_back({b, c, d});
    }
  return m;
}

Point torus_point(double a, double b) {
  return {(1 + 0.3 * std::cos(b)) * std::cos(a), (1 + 0.3 * std::cos(b)) * std::sin(a),
          0.3 * std::sin(b)};
}

std::vector<Point> sample_torus(std::size_t n, Density density, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> out;
  while (out.size() < n) {
    const double a = 2 * kPi * u(rng), b = 2 * kPi * u(rng);
    if (u(rng) * 1.3 > 1 + 0.3 * std::cos(b)) continue;  // area element
    const Point p = torus_point(a, b);
    if (keep_for_density(p, 1.3, density, rng)) out.push_back(p);
  }
  return out;
}

TriangleMesh torus_reference() {
  const int na = 720, nb = 240;
  TriangleMesh m;
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) m.vertices.push_back(torus_point(2 * kPi * i / na, 2 * kPi * j / nb));
  auto at = [&](int i, int j) { return Index((i % na) * nb + (j % nb)); };
  for (int i = 0; i < na; ++i)
    for (int j = 0; j < nb; ++j) {
      m.triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

}  // namespace

Shape sphere() {
  return {"sphere", 0,
          [](std::size_t n, Density d, unsigned s) {
            return sample_radial(n, d, s, UnitSphere{}, 1.0, 1.0);
          },
          [] { return radial_reference(UnitSphere{}, 400, 800); }};
}

Shape ellipsoid() {
  return {"ellipsoid", 0,
          [](std::size_t n, Density d, unsigned s) {
            const EllipsoidMap e;
            return sample_radial(n, d, s, e, 1.0 * 0.7 * 0.5 / 0.5, 1.0);
          },
          [] { return radial_reference(EllipsoidMap{}, 400, 800); }};
}

Shape torus() { return {"torus", 1, sample_torus, torus_reference}; }

Shape bumpy() {
  return {"bumpy", 0,
          [](std::size_t n, Density d, unsigned s) {
            static const Bumps bumps;
            return sample_radial(n, d, s, bumps, 3.0, 1.15);
          },
          [] { return radial_reference(Bumps{}, 600, 1200); }};
}

std::vector<Point> with_noise(std::vector<Point> pts, double sigma, double outlier_fraction,
                              unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, sigma);
  Eigen::AlignedBox3d box;
  for (const Point& p : pts) box.extend(p);
  for (Point& p : pts) p += Point(g(rng), g(rng), g(rng));
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t outliers = std::size_t(outlier_fraction * double(pts.size()));
  for (std::size_t i = 0; i < outliers; ++i)
    pts.push_back(box.min() + Point(u(rng), u(rng), u(rng)).cwiseProduct(box.sizes()));
  return pts;
}

double bbox_diagonal(const std::vector<Point>& points) {
  Eigen::AlignedBox3d box;
  for (const Point& p : points) box.extend(p);
  return box.diagonal().norm();
}

}  // namespace powercrust::test
