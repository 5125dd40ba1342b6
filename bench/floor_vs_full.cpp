// SPDX-License-Identifier: GPL-3.0-or-later
// The power crust against its floor, in one run. The floor is the work no
// implementation can skip: CGAL's Delaunay triangulation of the samples (+
// box corners), the poles, and CGAL's regular triangulation of the poles,
// written here as plainly as possible. Each case runs in a child process so
// that its peak memory is its own.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/progress.h"
#include "powercrust/reconstruct.h"
#include "shape_samples.h"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<int, K>;
using Delaunay = CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>>;
using Regular = CGAL::Regular_triangulation_3<K>;
using powercrust::Point;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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

// What a child reports: total seconds, peak KB, then per-phase seconds
// (Phase order) and the OpenMesh mesh building.
constexpr int kMeshSlot = powercrust::kPhaseCount;
using Report = std::array<double, 3 + powercrust::kPhaseCount>;

// Runs one measurement in a child, so that its peak memory is its own.
template <class F>
Report in_child(F&& f) {
  Report r;
  r.fill(-1);
  int fd[2];
  if (pipe(fd) != 0) return r;
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    Report mine = f();
    mine[1] = peak_kb();
    if (write(fd[1], mine.data(), sizeof mine) != sizeof mine) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  if (read(fd[0], r.data(), sizeof r) != sizeof r) r.fill(-1);
  close(fd[0]);
  waitpid(pid, nullptr, 0);
  return r;
}

Report floor_run(const std::vector<Point>& pts) {
  Report r;
  r.fill(0);
  r[0] = floor_seconds(pts);
  return r;
}

// The whole reconstruction plus the OpenMesh crust and medial axis meshes.
Report full_run(const std::vector<Point>& pts) {
  Report r;
  r.fill(0);
  const auto t0 = std::chrono::steady_clock::now();
  const powercrust::Result result = powercrust::reconstruct(pts);
  const auto t1 = std::chrono::steady_clock::now();
  const auto crust = powercrust::mesh::crust_mesh(result);
  const auto axis = powercrust::mesh::medial_axis_mesh(result);
  r[0] = seconds_since(t0);
  for (int p = 0; p < powercrust::kPhaseCount; ++p) r[2 + p] = result.stats.phase_seconds[p];
  r[2 + kMeshSlot] = seconds_since(t1);
  return r;
}

struct Arguments {
  std::vector<std::size_t> sizes;
  std::vector<std::string> shapes{"ellipsoid", "bumpy", "torus"};
  std::size_t floor_limit = SIZE_MAX;  // above this, the floor is not run
  std::size_t floor_limit_torus = 30000;
};

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr, "powercrust_bench: %s\nusage: powercrust_bench [--shapes a,b,...] "
               "[--floor-limit N] [--torus-floor-limit N] [N...]   (shapes: ellipsoid bumpy torus)\n",
               problem.c_str());
  std::exit(2);
}

std::size_t parse_count(const std::string& text) {
  char* end = nullptr;
  const unsigned long long n = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 10) usage("not a point count >= 10: '" + text + "'");
  return n;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--shapes" && i + 1 < argc) {
      a.shapes.clear();
      std::stringstream list(argv[++i]);
      for (std::string s; std::getline(list, s, ',');) {
        if (s != "ellipsoid" && s != "bumpy" && s != "torus") usage("unknown shape '" + s + "'");
        a.shapes.push_back(s);
      }
    } else if (arg == "--floor-limit" && i + 1 < argc) {
      a.floor_limit = parse_count(argv[++i]);
    } else if (arg == "--torus-floor-limit" && i + 1 < argc) {
      a.floor_limit_torus = parse_count(argv[++i]);
    } else if (!arg.empty() && arg[0] == '-') {
      usage("unknown option '" + arg + "'");
    } else {
      a.sizes.push_back(parse_count(arg));
    }
  }
  if (a.sizes.empty()) a.sizes = {10000, 100000};
  return a;
}

void print_header() {
  std::printf("%-9s %8s %8s %8s %6s %7s %7s |", "shape", "points", "floor s", "full s", "ratio",
              "floorB", "fullB");
  for (const char* name : {"prep", "DT", "poles", "PD", "label", "refine", "crust", "shape", "mesh"})
    std::printf(" %6s", name);
  std::printf("\n");
}

void print_row(const std::string& shape, std::size_t n, const Report& floor, const Report& full) {
  const bool has_floor = floor[0] >= 0;
  std::printf("%-9s %8zu ", shape.c_str(), n);
  if (has_floor) std::printf("%8.2f ", floor[0]);
  else std::printf("%8s ", "-");
  std::printf("%8.2f ", full[0]);
  if (has_floor) std::printf("%6.2f %7.0f ", full[0] / floor[0], floor[1] * 1024 / double(n));
  else std::printf("%6s %7s ", "-", "-");
  std::printf("%7.0f |", full[1] * 1024 / double(n));
  for (int p = 0; p <= kMeshSlot; ++p) std::printf(" %6.2f", full[2 + p]);
  std::printf("\n");
  std::fflush(stdout);
}

}  // namespace

// usage: powercrust_bench [--shapes ...] [N...] (default 10000 100000).
// The torus's floor (every pole in the regular triangulation) grows
// super-linearly; above --torus-floor-limit points it is not run ("-"), nor
// any floor above --floor-limit (10M points: the floor needs ~25 GB).
int main(int argc, char** argv) {
  const Arguments args = parse(argc, argv);
  print_header();
  for (const std::string& shape : args.shapes)
    for (std::size_t n : args.sizes) {
      const auto pts = powercrust::bench::sample_shape(shape, n);
      Report floor;
      floor.fill(-1);
      if (n <= args.floor_limit && (shape != "torus" || n <= args.floor_limit_torus))
        floor = in_child([&] { return floor_run(pts); });
      const Report full = in_child([&] { return full_run(pts); });
      print_row(shape, n, floor, full);
    }
  return 0;
}
