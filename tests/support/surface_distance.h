// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact point-to-triangle distances (CGAL AABB tree) for measuring how far
// a reconstruction is from the true surface, and the other way round.
#include <memory>

#include "powercrust/result.h"
#include "shapes.h"

namespace powercrust::test {

class MeshDistance {
 public:
  explicit MeshDistance(const TriangleMesh& mesh);
  ~MeshDistance();
  double distance(const Point& p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

// Fan triangulation of the crust's (convex) polygons.
TriangleMesh triangulate(const Crust& crust);

// n points on the mesh, area-weighted, plus all of its vertices.
std::vector<Point> surface_points(const TriangleMesh& mesh, std::size_t n, unsigned seed);

struct DistanceStats {
  double max = 0, mean = 0;
};
DistanceStats distances(const std::vector<Point>& from, const MeshDistance& to);

// The volume the crust's faces enclose: positive when they face outward,
// negative for an inside-out crust.
double enclosed_volume(const Crust& crust);

// Two-sided Hausdorff distance between a crust and a reference mesh,
// from n samples on each.
double hausdorff(const Crust& crust, const TriangleMesh& reference, std::size_t n);

}  // namespace powercrust::test
