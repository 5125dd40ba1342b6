// SPDX-License-Identifier: GPL-3.0-or-later
// What Options::noise_auto costs, in one run: on clean samples the estimate
// beside the reconstruction without it (the same output), on noisy samples
// (Gaussian noise, 1% of the diagonal unless --noise) the denoising it chose beside the
// rest of the reconstruction, and CGAL::jet_smooth_point_set with the same
// neighbours and rounds as the baseline of the smoothing; one and two
// threads.
//   noise_cost [SHAPE ...] [--sizes N,N,...] [--noise F]
// (default: ellipsoid torus bumpy, 20000,1000000, noise F = 0.01 of the
// diagonal; at 1M samples that is 7 spacings: --noise 0.0014 is the 20k
// level again, about one spacing)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/jet_smooth_point_set.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "powercrust/progress.h"
#include "powercrust/reconstruct.h"
#include "shape_samples.h"

namespace {

using powercrust::Options;
using powercrust::Point;
using powercrust::Result;

struct Run {
  Result result;
  double seconds = 0;
};

Run timed(const std::vector<Point>& pts, const Options& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Run run{powercrust::reconstruct(pts, o), 0};
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

std::vector<Point> noisy(std::vector<Point> pts, double of_diagonal) {
  Eigen::AlignedBox3d box;
  for (const Point& p : pts) box.extend(p);
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0, of_diagonal * box.diagonal().norm());
  for (Point& p : pts) p += Point(g(rng), g(rng), g(rng));
  return pts;
}

double cgal_jet_seconds(const std::vector<Point>& pts, unsigned neighbours, unsigned rounds,
                        unsigned threads) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> points;
  for (const Point& p : pts) points.emplace_back(p.x(), p.y(), p.z());
#ifdef CGAL_LINKED_WITH_TBB
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
#else
  (void)threads;
#endif
  const auto t0 = std::chrono::steady_clock::now();
  for (unsigned round = 0; round < rounds; ++round)
    CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(points, neighbours);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double denoising_seconds(const Result& r) {
  return r.stats.phase_seconds[static_cast<int>(powercrust::Phase::Denoising)];
}

void clean_case(const std::string& shape, const std::vector<Point>& pts, unsigned threads) {
  Options automatic, off;
  automatic.threads = off.threads = threads;
  off.noise_auto = false;
  const Run plain = timed(pts, off);
  const Run measured = timed(pts, automatic);
  const bool same = measured.result.crust.vertices == plain.result.crust.vertices &&
                    measured.result.crust.faces.indices == plain.result.crust.faces.indices;
  const double estimate = measured.result.stats.noise_estimate_seconds;
  std::printf("%-9s %8zu clean  %u thr  level %.3g: estimate %6.3f s, reconstruction %7.2f s "
              "without it: %5.1f%%; output %s\n",
              shape.c_str(), pts.size(), threads, measured.result.noise.level, estimate,
              plain.seconds, 100.0 * estimate / plain.seconds, same ? "identical" : "DIFFERENT");
}

void noisy_case(const std::string& shape, const std::vector<Point>& pts, unsigned threads) {
  Options o;
  o.threads = threads;
  const Run r = timed(pts, o);
  const double denoise = denoising_seconds(r.result);
  const double rest = r.seconds - denoise - r.result.stats.noise_estimate_seconds;
  const Options& used = r.result.options_used;
  const double cgal =
      cgal_jet_seconds(pts, used.smoothing_neighbors, used.smoothing_rounds, threads);
  std::printf("%-9s %8zu noisy  %u thr  level %.3g, smoothing %u: estimate %6.3f s, denoising "
              "%7.2f s, the rest %7.2f s: denoising %.2fx the rest; CGAL's jet smoothing %7.2f s "
              "(%.1fx ours)\n",
              shape.c_str(), pts.size(), threads, r.result.noise.level, used.smoothing_neighbors,
              r.result.stats.noise_estimate_seconds, denoise, rest, denoise / rest, cgal,
              cgal / denoise);
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a line per case as it ends, also into a file
  std::vector<std::string> shapes;
  std::vector<std::size_t> sizes = {20000, 1000000};
  double noise = 0.01;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--sizes" && i + 1 < argc) {
      sizes.clear();
      std::stringstream list(argv[++i]);
      for (std::string n; std::getline(list, n, ',');) sizes.push_back(std::stoul(n));
    } else if (a == "--noise" && i + 1 < argc) {
      noise = std::stod(argv[++i]);
    } else if (powercrust::bench::is_shape(a)) {
      shapes.push_back(a);
    } else {
      std::fprintf(stderr, "noise_cost: unknown shape or option '%s'\n", a.c_str());
      return 1;
    }
  }
  if (shapes.empty()) shapes = {"ellipsoid", "torus", "bumpy"};
  for (std::size_t n : sizes)
    for (const std::string& shape : shapes) {
      const auto pts = powercrust::bench::sample_shape(shape, n);
      const auto noisy_pts = noisy(pts, noise);
      for (unsigned threads : {1u, 2u}) {
        clean_case(shape, pts, threads);
        noisy_case(shape, noisy_pts, threads);
      }
    }
  return 0;
}
