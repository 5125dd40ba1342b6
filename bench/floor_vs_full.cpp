// SPDX-License-Identifier: GPL-3.0-or-later
// The power crust against its floor, in one run. The floor is the work no
// implementation can skip: CGAL's Delaunay triangulation of the samples (+
// box corners), the poles, and CGAL's regular triangulation of the poles,
// written here as plainly as possible. Each case runs in a child process so
// that its peak memory is its own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "powercrust/reconstruct.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>>;
using Regular = CGAL::Regular_triangulation_3<K>;
using powercrust::Point;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<Point> sample(const std::string& shape, std::size_t n) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts;
  while (pts.size() < n) {
    if (shape == "torus") {
      const double a = 2 * M_PI * u(rng), b = 2 * M_PI * u(rng);
      if (u(rng) * 1.3 > 1 + 0.3 * std::cos(b)) continue;
      pts.emplace_back((1 + 0.3 * std::cos(b)) * std::cos(a), (1 + 0.3 * std::cos(b)) * std::sin(a),
                       0.3 * std::sin(b));
      continue;
    }
    const Point d = Point(g(rng), g(rng), g(rng)).normalized();
    if (shape == "ellipsoid") pts.push_back(d.cwiseProduct(Point(1, 0.7, 0.5)));
    else pts.push_back(d * (1 + 0.1 * std::sin(5 * d.x()) * std::sin(5 * d.y()) * std::sin(5 * d.z())));
  }
  return pts;
}

// Delaunay + poles (farthest Voronoi vertex, farthest on the other side) +
// regular triangulation of the poles: the floor.
double floor_seconds(const std::vector<Point>& pts) {
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::AlignedBox3d box;
  for (const Point& p : pts) box.extend(p);
  std::vector<std::pair<K::Point_3, int>> input;
  for (std::size_t i = 0; i < pts.size(); ++i) input.push_back({{pts[i].x(), pts[i].y(), pts[i].z()}, int(i)});
  const Point c = box.center(), h = 2.5 * box.sizes();
  for (int k = 0; k < 8; ++k)
    input.push_back({{c.x() + (k & 1 ? h.x() : -h.x()), c.y() + (k & 2 ? h.y() : -h.y()),
                      c.z() + (k & 4 ? h.z() : -h.z())}, -1});
  Delaunay dt(input.begin(), input.end());
  std::vector<Point> p1(pts.size()), p2(pts.size());
  std::vector<double> d1(pts.size(), -1), d2(pts.size(), -1);
  std::vector<std::pair<Delaunay::Cell_handle, Point>> centres;
  for (auto cell : dt.finite_cell_handles()) {
    const K::Point_3 v = dt.dual(cell);
    centres.push_back({cell, Point(v.x(), v.y(), v.z())});
    for (int i = 0; i < 4; ++i) {
      const int s = cell->vertex(i)->info();
      if (s < 0) continue;
      const double d = (centres.back().second - pts[s]).squaredNorm();
      if (d > d1[s]) d1[s] = d, p1[s] = centres.back().second;
    }
  }
  for (const auto& [cell, v] : centres)
    for (int i = 0; i < 4; ++i) {
      const int s = cell->vertex(i)->info();
      if (s < 0 || (v - pts[s]).dot(p1[s] - pts[s]) >= 0) continue;
      const double d = (v - pts[s]).squaredNorm();
      if (d > d2[s]) d2[s] = d, p2[s] = v;
    }
  std::vector<Regular::Weighted_point> poles;
  for (std::size_t s = 0; s < pts.size(); ++s) {
    poles.emplace_back(K::Point_3(p1[s].x(), p1[s].y(), p1[s].z()), d1[s]);
    if (d2[s] >= 0) poles.emplace_back(K::Point_3(p2[s].x(), p2[s].y(), p2[s].z()), d2[s]);
  }
  Regular rt(poles.begin(), poles.end());
  return seconds_since(t0);
}

double peak_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss);
}

// Runs one measurement in a child; returns {seconds, peak KB}.
template <class F>
std::pair<double, double> in_child(F&& f) {
  int fd[2];
  if (pipe(fd) != 0) return {-1, -1};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const double r[2] = {f(), peak_kb()};
    if (write(fd[1], r, sizeof r) != sizeof r) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  double r[2] = {-1, -1};
  if (read(fd[0], r, sizeof r) != sizeof r) r[0] = r[1] = -1;
  close(fd[0]);
  waitpid(pid, nullptr, 0);
  return {r[0], r[1]};
}

}  // namespace

// usage: powercrust_bench [N...] (default 10000 100000); shapes ellipsoid, bumpy, torus.
int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::strtoul(argv[i], nullptr, 10));
  if (sizes.empty()) sizes = {10000, 100000};
  std::printf("%-10s %9s %9s %9s %7s %12s %12s\n", "shape", "points", "floor s", "full s",
              "ratio", "floor B/pt", "full B/pt");
  for (const char* shape : {"ellipsoid", "bumpy", "torus"})
    for (std::size_t n : sizes) {
      if (std::string(shape) == "torus" && n > 30000) continue;  // tubes: see issue 7
      const auto pts = sample(shape, n);
      const auto floor = in_child([&] { return floor_seconds(pts); });
      const auto full = in_child([&] {
        const auto t0 = std::chrono::steady_clock::now();
        powercrust::reconstruct(pts);
        return seconds_since(t0);
      });
      std::printf("%-10s %9zu %9.2f %9.2f %7.2f %12.0f %12.0f\n", shape, n, floor.first,
                  full.first, full.first / floor.first, floor.second * 1024 / double(n),
                  full.second * 1024 / double(n));
      std::fflush(stdout);
    }
  return 0;
}
