// SPDX-License-Identifier: GPL-3.0-or-later
// The sides of a sharp edge (edge_sides.h), on a noisy cube whose faces are
// known: next to an edge, the sharpened normals are the faces' normals and
// a sample's side leaves out the other face; on a face, away from edges,
// noise does not split the neighbourhood. And on a noisy slab a few
// spacings thick, whose two faces have parallel normals, the smoothing
// keeps each sample on its own face.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "internal/edge_sides.h"
#include "internal/nearest_samples.h"
#include "internal/sample_denoising.h"
#include "shapes.h"
#include "sharp_shapes.h"

namespace powercrust::test {
namespace {

using internal::bilateral_normal;
using internal::kSharpeningPasses;
using internal::principal_normal;
using internal::same_side;

constexpr unsigned kNeighbours = 48;   // the smoothing's fewest
constexpr unsigned kNormalCount = 24;  // edge_normals() below noise level 0.5

struct NoisyCube {
  SharpShape clean;
  std::vector<Point> samples;
  std::vector<std::vector<Index>> nearest;
};

NoisyCube noisy_cube(unsigned seed) {
  NoisyCube c{sampled_cube(20000, seed), {}, {}};
  c.samples = with_noise(c.clean.samples, 0.002 * 2 * std::sqrt(3.0), 0.0, seed + 1);
  const internal::NearestSamples tree(c.samples);
  for (std::size_t i = 0; i < c.samples.size(); ++i) c.nearest.push_back(tree.of(i, kNeighbours));
  return c;
}

// The face a clean sample lies on: the axis where it reaches +-1.
int face_axis(const Point& p) {
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(p[a]) > std::abs(p[axis])) axis = a;
  return axis;
}

// How many of the cube's three coordinates lie within `band` of +-1.
int coordinates_near_faces(const Point& p, double band) {
  int near = 0;
  for (int a = 0; a < 3; ++a) near += std::abs(p[a]) > 1.0 - band;
  return near;
}

std::vector<Point> sharpened(const NoisyCube& c, std::vector<Point> normals) {
  std::vector<Point> next(normals.size());
  for (int pass = 0; pass < kSharpeningPasses; ++pass) {
    for (std::size_t i = 0; i < normals.size(); ++i)
      next[i] = bilateral_normal(normals, c.nearest[i], kNormalCount);
    normals.swap(next);
  }
  return normals;
}

double share_within(const std::vector<Point>& normals, const std::vector<std::size_t>& which,
                    double degrees) {
  std::size_t good = 0;
  for (std::size_t i : which) {
    const double largest = normals[i].cwiseAbs().maxCoeff();  // a face's normal is an axis
    good += largest >= std::cos(degrees * M_PI / 180);
  }
  return double(good) / double(which.size());
}

TEST(EdgeSides, NormalsPartAtAnEdgeAndTheSideLeavesOutTheOtherFace) {
  const NoisyCube c = noisy_cube(21);
  const double spacing = c.clean.spacing();
  std::vector<Point> principal(c.samples.size());
  for (std::size_t i = 0; i < c.samples.size(); ++i)
    principal[i] = principal_normal(c.samples, c.nearest[i], kNormalCount);
  const std::vector<Point> normals = sharpened(c, principal);
  std::vector<std::size_t> at_edges, on_faces;
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    const Point& p = c.clean.samples[i];
    if (coordinates_near_faces(p, 1.5 * spacing) == 2) at_edges.push_back(i);
    if (coordinates_near_faces(p, 5 * spacing) == 1) on_faces.push_back(i);
  }
  const double before = share_within(principal, at_edges, 20),
               after = share_within(normals, at_edges, 20);
  std::size_t other_face = 0, left_out = 0, kept = 0, listed = 0;
  for (std::size_t i : at_edges) {
    const auto side = same_side(c.nearest[i], normals);
    for (Index j : c.nearest[i]) {
      // j's face, told by i's normal: the side i's normal chose.
      if (face_axis(c.clean.samples[j]) == face_axis(normals[i])) continue;
      if (coordinates_near_faces(c.clean.samples[j], 1.5 * spacing) == 2) continue;  // in doubt
      ++other_face;
      left_out += std::find(side.begin(), side.end(), j) == side.end();
    }
  }
  for (std::size_t i : on_faces) {
    kept += same_side(c.nearest[i], normals).size();
    listed += c.nearest[i].size();
  }
  std::printf("  noisy cube 20k: %zu samples within 1.5 spacings of an edge, normal within 20 "
              "degrees of a face's: %.1f%% principal, %.1f%% sharpened; other face's "
              "neighbours left out %.1f%%; on the faces %.2f%% of neighbours kept\n",
              at_edges.size(), 100 * before, 100 * after, 100.0 * left_out / other_face,
              100.0 * kept / listed);
  EXPECT_GT(after, 0.5);
  EXPECT_GT(after, before + 0.2);
  EXPECT_GT(double(left_out) / other_face, 0.9);
  EXPECT_GT(double(kept) / listed, 0.99);
}

// The faces z = +-thickness/2 of the slab [-1, 1]^2, `count` samples in all,
// area-uniform, with Gaussian noise of `noise` along every axis.
std::vector<Point> noisy_slab(std::size_t count, double thickness, double noise, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> along(-1.0, 1.0);
  std::normal_distribution<double> jitter(0.0, noise);
  std::vector<Point> samples;
  for (std::size_t i = 0; i < count; ++i) {
    const double z = (i % 2 ? 0.5 : -0.5) * thickness;
    samples.emplace_back(along(rng) + jitter(rng), along(rng) + jitter(rng), z + jitter(rng));
  }
  return samples;
}

// Where the smoothed samples of a noisy_slab lie against their own face,
// away from the rim: mean distance, and how many in the middle half of the
// slab or past its middle.
struct SlabSpread {
  std::size_t inside = 0, middle = 0, crossed = 0;
  double offset = 0;
};
SlabSpread slab_spread(const std::vector<Point>& samples, double thickness) {
  SlabSpread s;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Point& p = samples[i];
    if (std::abs(p.x()) > 0.8 || std::abs(p.y()) > 0.8) continue;
    ++s.inside;
    const double own = (i % 2 ? 0.5 : -0.5) * thickness;
    s.crossed += p.z() * own < 0;
    s.middle += std::abs(p.z()) < thickness / 4;
    s.offset += std::abs(p.z() - own);
  }
  s.offset /= double(s.inside);
  return s;
}

// A jet through both faces of a thin part lies between them: fitted there,
// the smoothing pulls the faces together (Berger et al.'s daratech, whose
// base is about four spacings thick, smoothed at 48 neighbours: genus 20
// with both faces in the fit, 8 with its own face only, as many as its
// holes). Three spacings are too thin: a sample's 24 nearest then reach
// the other face, and its principal normal lies in the plane.
TEST(EdgeSides, SmoothingKeepsTheFacesOfAThinPartApart) {
  const std::size_t count = 16000;
  const double spacing = std::sqrt(8.0 / count);  // two faces of area 4
  const double thickness = 4 * spacing;
  std::vector<Point> samples = noisy_slab(count, thickness, 0.3 * spacing, 5);
  internal::smooth_samples(samples, kNeighbours, 2, {}, [](double) {});
  const SlabSpread s = slab_spread(samples, thickness);
  std::printf("  noisy slab 4 spacings thick, 16k, smoothed: mean distance to its own face "
              "%.3f spacings, %zu of %zu in the middle half, %zu on the other face\n",
              s.offset / spacing, s.middle, s.inside, s.crossed);
  EXPECT_LT(s.offset, 0.15 * spacing);
  EXPECT_EQ(s.middle, 0u);
  EXPECT_EQ(s.crossed, 0u);
}

// Thinner than that, the heights no longer part, but a scan's oriented
// normals still do: the two faces were seen from opposite sides. With
// them, each jet is fitted to the samples facing its way.
TEST(EdgeSides, OrientedNormalsKeepTheFacesOfAThinnerPartApart) {
  const std::size_t count = 16000;
  const double spacing = std::sqrt(8.0 / count);
  const double thickness = 2 * spacing;
  const std::vector<Point> noisy = noisy_slab(count, thickness, 0.3 * spacing, 7);
  std::vector<Point> oriented(count);
  for (std::size_t i = 0; i < count; ++i) oriented[i] = Point(0, 0, i % 2 ? 1.0 : -1.0);
  std::vector<Point> with = noisy, without = noisy;
  internal::smooth_samples(with, kNeighbours, 2, {}, [](double) {}, oriented);
  internal::smooth_samples(without, kNeighbours, 2, {}, [](double) {});
  const SlabSpread a = slab_spread(with, thickness), b = slab_spread(without, thickness);
  std::printf("  noisy slab 2 spacings thick, smoothed with / without its normals: mean distance "
              "to its own face %.3f / %.3f spacings, %zu / %zu of %zu in the middle half\n",
              a.offset / spacing, b.offset / spacing, a.middle, b.middle, a.inside);
  EXPECT_LT(a.offset, 0.15 * spacing);
  EXPECT_EQ(a.crossed, 0u);
  EXPECT_LT(a.middle, b.middle);
  // Unoriented normals (each sign at random) say nothing of sides: ignored.
  std::mt19937 rng(8);
  for (Point& n : oriented)
    if (rng() % 2) n = -n;
  std::vector<Point> unoriented = noisy;
  internal::smooth_samples(unoriented, kNeighbours, 2, {}, [](double) {}, oriented);
  EXPECT_EQ(unoriented, without);
}

// Where random samples leave a strip along an edge, the crust cuts the
// edge off there; the smoothing's last round also proposes points where
// the faces' planes meet (edge_samples.h). On a noisy cube they must line
// the edges closely and all along, and stay on them.
TEST(EdgeSamples, TheSmoothingLinesANoisyCubesEdgesWithPoints) {
  NoisyCube c = noisy_cube(31);
  const double spacing = c.clean.spacing();
  std::vector<Point> added;
  internal::smooth_samples(c.samples, kNeighbours, 2, {}, [](double) {}, {}, &added);
  std::size_t off = 0, far_off = 0;
  for (const Point& q : added) {
    // The distance to the cube's edges: from the two coordinates nearest +-1.
    Point a = q.cwiseAbs();
    std::sort(a.data(), a.data() + 3);
    const double to_edge = std::hypot(a[1] - 1.0, a[2] - 1.0);
    off += to_edge > 0.5 * spacing;
    far_off += to_edge > 1.5 * spacing;
  }
  // Every true edge point's nearest added point, by brute force (few).
  std::size_t covered = 0;
  for (const Point& e : c.clean.edge_points) {
    double best = INFINITY;
    for (const Point& q : added) best = std::min(best, (q - e).norm());
    covered += best <= spacing;
  }
  const double share = double(covered) / double(c.clean.edge_points.size());
  std::printf("  noisy cube 20k, smoothed: %zu edge points added, %zu more than 0.5 spacings "
              "from an edge (%zu more than 1.5); %.1f%% of the edges within a spacing of one\n",
              added.size(), off, far_off, 100 * share);
  EXPECT_GT(share, 0.8);
  EXPECT_LT(double(off), 0.05 * double(added.size()));
  EXPECT_LT(double(far_off), 0.01 * double(added.size()));
}

// The smoothing rounds a noisy cube's corners about two spacings deep, so
// that the sides of the samples there mix the faces with the rounding and
// their planes are not flat: the corners are looked at again among more
// neighbours, whose faces reach past the rounding (edge_samples.h
// Search::RoundedCorner). Every corner must get a point within 0.75
// spacings (measured: the farthest 0.51; before that second look, 10 of
// the 32 had none within half a spacing, the farthest 1.29).
TEST(EdgeSamples, TheSmoothingPutsPointsOnANoisyCubesCorners) {
  std::size_t reached = 0, corners = 0;
  double worst = 0;
  for (unsigned seed : {51u, 53u, 55u, 57u}) {
    NoisyCube c = noisy_cube(seed);
    const double spacing = c.clean.spacing();
    std::vector<Point> added;
    internal::smooth_samples(c.samples, kNeighbours, 2, {}, [](double) {}, {}, &added);
    for (int k = 0; k < 8; ++k) {
      const Point corner((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
      double nearest = INFINITY;
      for (const Point& q : added) nearest = std::min(nearest, (q - corner).norm());
      for (const Point& q : c.samples) nearest = std::min(nearest, (q - corner).norm());
      worst = std::max(worst, nearest / spacing);
      reached += nearest <= 0.75 * spacing;
      ++corners;
    }
  }
  std::printf("  4 noisy cubes 20k, smoothed: %zu of %zu corners with a point within 0.75 "
              "spacings; the farthest corner's nearest point %.2f spacings away\n",
              reached, corners, worst);
  EXPECT_EQ(reached, corners);
}

// Noise of about a spacing leaves samples smoothed onto one face beyond
// the plane of the other, past the edge, where the crust then bulges; the
// smoothing moves them back onto the edge (edge_samples.h within_edges).
// Measured on a 20k cube under noise of 1% of the diagonal: samples past
// both faces of an edge by more than half a spacing.
TEST(EdgeSides, TheSmoothingMovesSamplesPastANoisyCubesEdgesBackOntoThem) {
  const SharpShape clean = sampled_cube(20000, 41);
  const double spacing = clean.spacing();
  std::vector<Point> samples = with_noise(clean.samples, 0.01 * 2 * std::sqrt(3.0), 0.0, 42);
  const auto past_edges = [&](const std::vector<Point>& points, double by) {
    std::size_t count = 0;
    for (const Point& q : points) {
      Point a = q.cwiseAbs();
      std::sort(a.data(), a.data() + 3);
      count += std::min(a[1], a[2]) > 1.0 && std::hypot(a[1] - 1.0, a[2] - 1.0) > by;
    }
    return count;
  };
  const std::size_t before = past_edges(samples, 0.5 * spacing);
  internal::smooth_samples(samples, kNeighbours, 2, {}, [](double) {});
  const std::size_t after = past_edges(samples, 0.5 * spacing),
                    far = past_edges(samples, 1.0 * spacing);
  std::printf("  noisy cube 20k, noise 1%% of the diagonal: %zu samples more than 0.5 spacings "
              "past an edge before the smoothing, %zu after (%zu more than 1)\n",
              before, after, far);
  EXPECT_LT(after, before / 10);
  EXPECT_EQ(far, 0u);
}

}  // namespace
}  // namespace powercrust::test
