// SPDX-License-Identifier: GPL-3.0-or-later
#include "reference_runs.h"

#include <array>
#include <chrono>
#include <vector>

#include <CGAL/Advancing_front_surface_reconstruction.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/IO/read_points.h>

namespace powercrust::bench {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

double advancing_front_seconds(const std::string& xyz, const std::string& ply) {
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<K::Point_3> points;
  if (!CGAL::IO::read_points(xyz, std::back_inserter(points))) return -1;
  std::vector<std::array<std::size_t, 3>> triangles;
  CGAL::advancing_front_surface_reconstruction(points.begin(), points.end(),
                                               std::back_inserter(triangles));
  if (!CGAL::IO::write_polygon_soup(ply, points, triangles)) return -1;
  return since(t0);
}

double delaunay_seconds(const std::string& xyz) {
  std::vector<K::Point_3> points;
  if (!CGAL::IO::read_points(xyz, std::back_inserter(points))) return -1;
  const auto t0 = std::chrono::steady_clock::now();
  const CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
  const double seconds = since(t0);
  return dt.number_of_vertices() > 0 ? seconds : -1;
}

}  // namespace powercrust::bench
