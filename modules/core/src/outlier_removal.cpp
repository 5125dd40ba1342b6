// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "internal/parallel_blocks.h"
#include "internal/sample_denoising.h"

namespace powercrust::internal {
namespace {

// Enough neighbours that a sample on a surface sees a disc around it, few
// enough that a cluster of a handful of outliers still looks sparse.
constexpr unsigned kOutlierNeighbors = 24;
// Samples per block between progress reports (25 neighbours: about 2 us).
constexpr std::size_t kOutlierBlock = 1u << 16;

struct NeighbourDistances {
  double mean = 0;     // CGAL::compute_average_spacing of the sample
  double squared = 0;  // the mean squared distance of CGAL::remove_outliers
};

// As CGAL defines both: over the sample's k + 1 nearest, itself included
// at distance 0, so that the test flags what CGAL::remove_outliers (with
// threshold_percent 100) flagged before the kd-tree was shared.
NeighbourDistances distances_of(const std::vector<Point>& samples, const NearestSamples& tree,
                                std::size_t i) {
  const std::vector<Index> nearest = tree.of(i, kOutlierNeighbors + 1);
  NeighbourDistances d;
  for (Index j : nearest) {
    const double d2 = (samples[j] - samples[i]).squaredNorm();
    d.mean += std::sqrt(d2);
    d.squared += d2;
  }
  d.mean /= double(nearest.size());
  d.squared /= double(nearest.size());
  return d;
}

// A sample stands off a cleanly sampled surface when the surface next to
// it is sampled cleanly (the plane of one of its kPlaneOwners nearest
// samples, through that sample's kPlaneSize nearest, fits them within
// kCleanFit of the local spacing RMS) and yet no plane through the sample
// and two of its kPlaneTriples nearest holds a patch of its
// kOutlierNeighbors nearest (holds_a_patch). A sample on the surface lies
// in the plane of its own face's neighbours, also next to an edge or at a
// corner; an outlier a spacing or more off the surface meets such a plane
// only along a line. Such outliers lie within a few spacings of the
// surface, where their distances to their nearest look like anyone's
// (what find_outlier_samples measures), and the crust, passing through
// every sample, spikes out to each. Measured (ctest OffSurfaceOutliers):
// on clean 20k cubes and cylinders on cubes, 87-96% of outliers a spacing
// or more off the surface found, and 0-2 of the samples (next to an edge)
// over 10 draws each; with a band of 0.15
// spacings one sample at the rim of the cylinder went, with 0.25 only
// 84-88% were found. Under noise no plane is that clean, but locally clean
// patches of a noisy scan mislead: the caller runs it on clean input only.
constexpr double kCleanFit = 0.15;
constexpr std::size_t kPlaneOwners = 6;
constexpr std::size_t kPlaneSize = 8;
constexpr std::size_t kSupport = 6;
constexpr std::size_t kPlaneTriples = 12;
constexpr double kLeastSine = 0.3;
constexpr double kLeastWidth = 0.3;
constexpr double kSupportBand = 0.2;
// Outliers next to each other spoil each other's planes: the neighbours of
// those found are looked at again, this many times in all.
constexpr int kOffSurfacePasses = 3;

// The squared distances among the points, row by row, and their mean
// distance to the nearest other.
double spacing_of(const std::vector<Point>& pts, std::vector<double>& d2) {
  const std::size_t m = pts.size();
  d2.resize(m * m);
  double sum = 0;
  for (std::size_t a = 0; a < m; ++a) {
    double nearest2 = std::numeric_limits<double>::infinity();
    for (std::size_t b = 0; b < m; ++b) {
      d2[a * m + b] = (pts[a] - pts[b]).squaredNorm();
      if (b != a) nearest2 = std::min(nearest2, d2[a * m + b]);
    }
    sum += std::sqrt(nearest2);
  }
  return sum / double(m);
}

// Does the plane of one of the first kPlaneOwners points, through its
// kPlaneSize nearest, fit them within `tolerance` RMS?
bool clean_nearby(const std::vector<Point>& pts, const std::vector<double>& d2, double tolerance) {
  const std::size_t m = pts.size();
  std::vector<int> by_distance(m);
  for (std::size_t a = 0; a < kPlaneOwners; ++a) {
    std::iota(by_distance.begin(), by_distance.end(), 0);
    std::partial_sort(by_distance.begin(), by_distance.begin() + kPlaneSize, by_distance.end(),
                      [&](int x, int y) { return d2[a * m + x] < d2[a * m + y]; });
    Point centre = Point::Zero();
    for (std::size_t k = 0; k < kPlaneSize; ++k) centre += pts[by_distance[k]];
    centre /= double(kPlaneSize);
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (std::size_t k = 0; k < kPlaneSize; ++k) {
      const Point d = pts[by_distance[k]] - centre;
      cov += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov, Eigen::EigenvaluesOnly);
    if (std::max(0.0, eig.eigenvalues()(0)) < tolerance * tolerance * double(kPlaneSize))
      return true;
  }
  return false;
}

// Does the plane through p with normal `unit` hold kSupport of the points
// within kSupportBand spacings, spread across it? An outlier a spacing or
// more above a face meets a plane through it and the face only along a
// line, and a row of samples along that line is no patch of surface: the
// points held must spread kLeastWidth spacings (RMS) across it both ways. Measured on a random clean plane sampled at 20k
// cube density: outliers 1 to 3 spacings above it were held by such rows
// in 31 of 300 draws without this, in none with it.
bool holds_a_patch(const Point& p, const Point& unit, const std::vector<Point>& pts,
                   double spacing) {
  const double band = kSupportBand * spacing;
  std::vector<Point> held;
  for (const Point& q : pts)
    if (std::abs((q - p).dot(unit)) <= band) held.push_back(q);
  if (held.size() < kSupport) return false;
  Point centre = Point::Zero();
  for (const Point& q : held) centre += q;
  centre /= double(held.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Point& q : held) {
    const Point d = (q - centre) - (q - centre).dot(unit) * unit;
    cov += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / double(held.size()),
                                                           Eigen::EigenvaluesOnly);
  // In-plane spreads: eigenvalues 1 and 2 (0 is along the normal).
  const double width = kLeastWidth * spacing;
  return eig.eigenvalues()(1) >= width * width;
}

// Does a plane through p and two of the first kPlaneTriples points hold a
// patch of the points? Pairs nearly in line with p fix no plane; when no
// pair fixes one, nothing is known and the answer is yes.
bool in_some_plane(const Point& p, const std::vector<Point>& pts, double spacing) {
  bool fixed = false;
  for (std::size_t a = 0; a < kPlaneTriples; ++a)
    for (std::size_t b = a + 1; b < kPlaneTriples; ++b) {
      const Point u = pts[a] - p, v = pts[b] - p;
      const Point n = u.cross(v);
      if (!(n.norm() > kLeastSine * u.norm() * v.norm())) continue;
      fixed = true;
      if (holds_a_patch(p, n.normalized(), pts, spacing)) return true;
    }
  return !fixed;
}

bool stands_off(const std::vector<Point>& samples, const std::vector<Index>& nearest) {
  if (nearest.size() < kOutlierNeighbors + 1) return false;
  std::vector<Point> pts(nearest.size() - 1);
  for (std::size_t a = 0; a < pts.size(); ++a) pts[a] = samples[nearest[a + 1]];
  std::vector<double> d2;
  const double spacing = spacing_of(pts, d2);
  return clean_nearby(pts, d2, kCleanFit * spacing) &&
         !in_some_plane(samples[nearest[0]], pts, spacing);
}

}  // namespace

void flag_off_surface_samples(const std::vector<Point>& samples, const NearestSamples& tree,
                              std::vector<std::uint8_t>& outlier,
                              const std::function<void(double)>& fraction) {
  const std::size_t n = samples.size();
  if (n <= kOutlierNeighbors) return;
  std::vector<Index> look(tree.spatial_order());
  std::vector<std::vector<Index>> nearest(n);
  for (int pass = 0; pass < kOffSurfacePasses && !look.empty(); ++pass) {
    std::vector<std::uint8_t> off(look.size(), 0);
    const double from = double(pass) / kOffSurfacePasses, to = double(pass + 1) / kOffSurfacePasses;
    parallel_blocks(look.size(), kOutlierBlock, from, to, fraction, [&](std::size_t j) {
      const Index i = look[j];
      if (outlier[i]) return;
      nearest[i] = tree.of(i, kOutlierNeighbors + 1, outlier);
      off[j] = stands_off(samples, nearest[i]);
    });
    // Each pass reads the last one's flags only: the same on any thread count.
    std::vector<std::uint8_t> again(n, 0);
    bool found = false;
    for (std::size_t j = 0; j < look.size(); ++j)
      if (off[j]) outlier[look[j]] = 1, found = true;
    if (!found) break;
    for (std::size_t j = 0; j < look.size(); ++j) {
      const Index i = look[j];
      if (outlier[i]) continue;
      for (Index k : nearest[i])
        if (outlier[k] && k != i) again[i] = 1;
    }
    std::vector<Index> next;
    for (Index i : tree.spatial_order())
      if (again[i]) next.push_back(i);
    look.swap(next);
  }
}

std::vector<std::uint8_t> find_outlier_samples(const std::vector<Point>& samples,
                                               const NearestSamples& tree, double factor,
                                               const std::function<void(double)>& fraction) {
  const std::size_t n = samples.size();
  std::vector<std::uint8_t> outlier(n, 0);
  if (n <= kOutlierNeighbors) return outlier;
  std::vector<NeighbourDistances> d(n);
  const std::vector<Index>& order = tree.spatial_order();
  parallel_blocks(n, kOutlierBlock, 0.0, 1.0, fraction, [&](std::size_t j) {
    d[order[j]] = distances_of(samples, tree, order[j]);
  });
  double spacing = 0;
  for (const NeighbourDistances& di : d) spacing += di.mean;
  spacing /= double(n);
  const double threshold = factor * spacing;
  for (std::size_t i = 0; i < n; ++i) outlier[i] = d[i].squared >= threshold * threshold;
  return outlier;
}

}  // namespace powercrust::internal
