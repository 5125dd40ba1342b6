// SPDX-License-Identifier: GPL-3.0-or-later
#include "surface_distance.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

namespace powercrust::test {
namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

K::Point_3 to_cgal(const Point& p) { return {p.x(), p.y(), p.z()}; }
}  // namespace

struct MeshDistance::Tree {
  Triangles triangles;
  test::Tree tree;
};

MeshDistance::MeshDistance(const TriangleMesh& mesh) : tree_(new Tree) {
  for (const auto& t : mesh.triangles) {
    K::Triangle_3 tri(to_cgal(mesh.vertices[t[0]]), to_cgal(mesh.vertices[t[1]]),
                      to_cgal(mesh.vertices[t[2]]));
    if (!tri.is_degenerate()) tree_->triangles.push_back(tri);
  }
  tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
  tree_->tree.accelerate_distance_queries();
}

MeshDistance::~MeshDistance() = default;

double MeshDistance::distance(const Point& p) const {
  return std::sqrt(CGAL::to_double(tree_->tree.squared_distance(to_cgal(p))));
}

TriangleMesh triangulate(const Crust& crust) {
  TriangleMesh m;
  m.vertices = crust.vertices;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    for (std::uint32_t k = 1; k + 1 < crust.faces.degree(f); ++k)
      m.triangles.push_back({c[0], c[k], c[k + 1]});
  }
  return m;
}

std::vector<Point> surface_points(const TriangleMesh& mesh, std::size_t n, unsigned seed) {
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& t : mesh.triangles) {
    total += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                       .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]])
                       .norm();
    cumulative.push_back(total);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> out(mesh.vertices.begin(), mesh.vertices.end());
  for (std::size_t i = 0; i < n && total > 0; ++i) {
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total);
    const auto& t = mesh.triangles[std::min<std::size_t>(it - cumulative.begin(),
                                                         mesh.triangles.size() - 1)];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Point& p0 = mesh.vertices[t[0]];
    out.push_back(p0 + a * (mesh.vertices[t[1]] - p0) + b * (mesh.vertices[t[2]] - p0));
  }
  return out;
}

DistanceStats distances(const std::vector<Point>& from, const MeshDistance& to) {
  DistanceStats s;
  for (const Point& p : from) {
    const double d = to.distance(p);
    s.max = std::max(s.max, d);
    s.mean += d;
  }
  if (!from.empty()) s.mean /= double(from.size());
  return s;
}

double hausdorff(const Crust& crust, const TriangleMesh& reference, std::size_t n) {
  const TriangleMesh mesh = triangulate(crust);
  const double forward = distances(surface_points(mesh, n, 1), MeshDistance(reference)).max;
  const double backward = distances(surface_points(reference, n, 2), MeshDistance(mesh)).max;
  return std::max(forward, backward);
}

double enclosed_volume(const Crust& crust) {
  double v = 0;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    const Index* c = crust.faces.begin(f);
    for (std::uint32_t k = 1; k + 1 < crust.faces.degree(f); ++k)
      v += crust.vertices[c[0]].dot(crust.vertices[c[k]].cross(crust.vertices[c[k + 1]])) / 6;
  }
  return v;
}

}  // namespace powercrust::test
