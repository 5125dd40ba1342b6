// SPDX-License-Identifier: GPL-3.0-or-later
#include "internal/edge_samples.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "internal/edge_sides.h"
#include "internal/local_quadric.h"

namespace powercrust::internal {
namespace {

// An edge's two sides need as many samples as the smoothing's faces.
constexpr std::size_t kFewestOnSide = 7;
// A corner's third face may show only a few samples among the neighbours
// of one next to the corner; a plane needs three.
constexpr std::size_t kFewestOnCornerSide = 4;
constexpr std::size_t kFewestOnPlane = 3;
// Samples this many RMS residuals off a face's first plane are left out
// of the second: rounded by the smoothing next to an edge, or of the
// other face.
constexpr double kTrimResiduals = 2.0;
// How far, in the sample's spacings, the meeting point may lie from the
// sample, and from the nearest sample of each other side: the strips that
// the crust cuts off reach about 1.2 spacings from the edge (20k cube,
// noise of 0.2% of the diagonal); beyond 2 the faces' planes are
// extrapolated over more than their own width.
constexpr double kEdgeReach = 2.0;
// The wider look (Search::RoundedCorner) at a corner that the smoothing rounded:
// kCornerNeighbours times the neighbours reach past the rounding, about
// two spacings deep under noise of 0.2% of the diagonal, onto the flat
// parts of the faces, so their planes are extrapolated over less than
// their own width up to 3 spacings away.
constexpr double kWideReach = 3.0;
// Proposals within kEdgeGap spacings of a kept proposal, or kSampleGap of
// a sample, add nothing the crust can use: they are dropped. A sample
// half a spacing from an edge still lets the crust cut it.
constexpr double kEdgeGap = 0.5;
constexpr double kSampleGap = 0.15;
// The thinning's grid looks this many cells each way at most.
constexpr std::int64_t kMostCellsAway = 4;
// How far an edge must go on past a proposal, in spacings (edge_goes_on).
constexpr double kEdgeAhead = 0.5;
// Points laid along each edge from a corner, half a spacing apart.
constexpr int kCornerSteps = 4;
// The most RMS residual, in spacings, of a face's plane: noise the
// smoothing left, or curvature. Measured on 20k shapes: a median 0.05-0.07
// under noise of 0.2% of the diagonal, 0.19 under 1%, where edge points
// put the crust of the cylinder on a cube 3.2% of the diagonal from the
// true surface instead of 2.7% (at 0.1: 2.6%).
constexpr double kMostFaceResidual = 0.1;
// The least |det| of a corner's three unit normals (1 at a cube's corner).
constexpr double kCornerVolume = 0.5;
// A point laid along a corner's edge must have a sample within this many
// spacings: an edge whose direction the faces' fits got wrong leaves them.
constexpr double kFanNear = 1.0;
// Alternating projections between planes meeting at 30 degrees or more
// shrink the distance to their meeting point by cos^2(30) or less a step:
// 64 steps are 1e-8 of the start.
constexpr int kProjectionSteps = 64;
// The spacing of a sample: the mean distance to its 6 nearest.
constexpr std::size_t kSpacingNeighbours = 6;

double spacing(const std::vector<Point>& samples, const std::vector<Index>& nearest) {
  const std::size_t m = std::min(kSpacingNeighbours + 1, nearest.size());
  double sum = 0;
  for (std::size_t k = 1; k < m; ++k) sum += (samples[nearest[k]] - samples[nearest[0]]).norm();
  return m > 1 ? sum / double(m - 1) : 0.0;
}

// The part of `group` (same_side of its first entry, the seed) on the
// seed's own sheet and, with oriented normals, facing its way.
std::vector<Index> side_of_first(const std::vector<Point>& samples, std::vector<Index> group,
                                 const std::vector<Point>& normals,
                                 const std::vector<Point>& oriented) {
  const Point seed_normal = normals[group[0]];
  std::vector<Index> side = same_sheet(samples, std::move(group), seed_normal);
  if (!oriented.empty()) side = same_facing(std::move(side), oriented);
  return side;
}

// The position in `entries` of the one whose normal the most entries share
// (same_side), the first of those tied.
std::size_t largest_group(const std::vector<Index>& entries, const std::vector<Point>& normals) {
  std::size_t best = 0, best_count = 0;
  for (std::size_t a = 0; a < entries.size(); ++a) {
    std::size_t count = 0;
    for (Index b : entries)
      count += std::abs(normals[entries[a]].dot(normals[b])) >= kSideCos;
    if (count > best_count) best = a, best_count = count;
  }
  return best;
}

// The entries of `from` not in `taken` (both short lists).
std::vector<Index> without(const std::vector<Index>& from, const std::vector<Index>& taken) {
  std::vector<Index> rest;
  for (Index j : from)
    if (std::find(taken.begin(), taken.end(), j) == taken.end()) rest.push_back(j);
  return rest;
}

// The point where the faces meet, by alternating projections from p: on
// two planes, the point of their line nearest p. nullopt when they do not
// settle on a common point.
std::optional<Point> meeting_point(const std::vector<LocalQuadric>& faces, Point p, double scale) {
  for (int step = 0; step < kProjectionSteps; ++step) {
    const Point start = p;
    for (const LocalQuadric& face : faces) p = project(face, p);
    if (!p.allFinite()) return std::nullopt;
    if ((p - start).norm() <= 1e-9 * scale) break;
  }
  for (const LocalQuadric& face : faces)
    if ((project(face, p) - p).norm() > 1e-3 * scale) return std::nullopt;
  return p;
}

// Whether the edge of two sides goes on past p both ways: samples of
// each side lie beyond p along the edge's direction `along`, each way,
// by kEdgeAhead spacings. Past a corner whose third face went unseen, the
// two faces' planes still meet on a line that runs out of the solid;
// their samples stop at the corner.
bool edge_goes_on(const std::vector<Point>& samples, const std::vector<Index>& side,
                  const Point& p, const Point& along, double ahead) {
  bool before = false, after = false;
  for (Index j : side) {
    const double t = (samples[j] - p).dot(along);
    before |= t < -ahead;
    after |= t > ahead;
  }
  return before && after;
}

// The least-squares plane through `side`, as a LocalQuadric of height 0
// (so that project() moves onto it); invalid below kFewestOnPlane samples.
LocalQuadric plane_through(const std::vector<Point>& samples, const std::vector<Index>& side) {
  LocalQuadric q;
  if (side.size() < kFewestOnPlane) return q;
  for (Index j : side) q.centre += samples[j];
  q.centre /= double(side.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (Index j : side) cov += (samples[j] - q.centre) * (samples[j] - q.centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
  // Collinear samples span no plane.
  if (!(eigen.eigenvalues()(1) > 1e-12 * eigen.eigenvalues()(2))) return q;
  q.frame = eigen.eigenvectors();
  q.scale = std::sqrt(cov.trace() / double(side.size()));
  q.rms_residual = std::sqrt(std::max(0.0, eigen.eigenvalues()(0)) / double(side.size()));
  q.valid = q.scale > 0;
  return q;
}

// A face's plane, fitted again without the samples more than
// kTrimResiduals of its RMS residual off it: once, or on samples lying on
// their faces until none is left that far off (SampleNoise). A plane, not the smoothing's
// jet: a jet fitted to a face's few samples next to a corner bends with
// their noise where it is extrapolated to the corner (20k cube, noise
// 0.2%: corner points a median 0.023 from the corners with faces, 0.011
// with planes, 0.33 spacings).
LocalQuadric face_fit(const std::vector<Point>& samples, const std::vector<Index>& side,
                      SampleNoise noise) {
  LocalQuadric fit = plane_through(samples, side);
  std::vector<Index> members = side;
  // Each trim leaves fewer samples: at most as many trims as samples.
  const std::size_t trims = noise == SampleNoise::Smoothed ? 1 : side.size();
  for (std::size_t trim = 0; trim < trims && fit.valid; ++trim) {
    std::vector<Index> kept;
    for (Index j : members)
      if (std::abs((samples[j] - fit.centre).dot(fit.frame.col(0))) <=
          kTrimResiduals * fit.rms_residual)
        kept.push_back(j);
    if (kept.size() == members.size()) break;
    const LocalQuadric trimmed = plane_through(samples, kept);
    if (!trimmed.valid) break;
    fit = trimmed;
    members.swap(kept);
  }
  return fit;
}

// The plane through `side` across the mean of its members' normals
// (sharpened, edge_sides.h), through their mean after dropping those
// kTrimResiduals RMS heights off it.
LocalQuadric normal_plane(const std::vector<Point>& samples, const std::vector<Index>& side,
                          const std::vector<Point>& normals) {
  LocalQuadric q;
  if (side.size() < kFewestOnPlane) return q;
  Point n = Point::Zero();
  const Point& first = normals[side[0]];
  for (Index j : side) n += first.dot(normals[j]) < 0 ? Point(-normals[j]) : normals[j];
  if (!(n.norm() > 0)) return q;
  n.normalize();
  const auto centre_of = [&](const std::vector<Index>& members) {
    Point c = Point::Zero();
    for (Index j : members) c += samples[j];
    return Point(c / double(members.size()));
  };
  q.centre = centre_of(side);
  double sum = 0;
  for (Index j : side) sum += std::pow((samples[j] - q.centre).dot(n), 2);
  q.rms_residual = std::sqrt(sum / double(side.size()));
  std::vector<Index> kept;
  for (Index j : side)
    if (std::abs((samples[j] - q.centre).dot(n)) <= kTrimResiduals * q.rms_residual)
      kept.push_back(j);
  if (kept.size() >= kFewestOnPlane) q.centre = centre_of(kept);
  const Point helper = std::abs(n.x()) < 0.9 ? Point::UnitX() : Point::UnitY();
  const Point u = n.cross(helper).normalized();
  q.frame.col(0) = n;
  q.frame.col(1) = u;
  q.frame.col(2) = n.cross(u);
  double spread = 0;
  for (Index j : side) spread += (samples[j] - q.centre).squaredNorm();
  q.scale = std::sqrt(spread / double(side.size()));
  q.valid = q.scale > 0;
  return q;
}

bool apart(const LocalQuadric& a, const LocalQuadric& b) {
  return std::abs(a.frame.col(0).dot(b.frame.col(0))) < kSideCos;
}

double nearest_distance(const std::vector<Point>& samples, const std::vector<Index>& side,
                        const Point& p) {
  double best = INFINITY;
  for (Index j : side) best = std::min(best, (samples[j] - p).norm());
  return best;
}

// The directions in which the edges leave a corner: where each two sides'
// faces meet, turned towards their samples.
std::array<Point, 3> corner_edges(const std::vector<Point>& samples,
                                  const std::vector<std::vector<Index>>& sides,
                                  const std::vector<LocalQuadric>& faces, const Point& corner) {
  std::array<Point, 3> edges;
  for (int e = 0; e < 3; ++e) {
    const int a = e, b = (e + 1) % 3;
    Point along = faces[a].frame.col(0).cross(faces[b].frame.col(0)).normalized();
    double towards = 0;
    for (int s : {a, b})
      for (Index j : sides[s]) towards += (samples[j] - corner).dot(along);
    edges[e] = towards < 0 ? Point(-along) : along;
  }
  return edges;
}

// The sides among a sample's neighbours (up to three, largest first) and
// their faces' planes.
struct Sides {
  std::vector<std::vector<Index>> members;
  std::vector<LocalQuadric> faces;
};
// How a side's face is fitted: by a trimmed least-squares plane through
// its samples (face_fit), or across its members' sharpened normals
// (normal_plane).
enum class FacePlanes { Fitted, ByNormals };

Sides sides_of(const std::vector<Point>& samples, const std::vector<Index>& nearest,
               const std::vector<Point>& normals, const std::vector<Point>& oriented,
               FacePlanes planes, SampleNoise noise = SampleNoise::Smoothed) {
  Sides found;
  std::vector<Index> rest = nearest;
  // Largest first: a side seeded by a sample right at the edge, with a
  // normal between the faces', would mix them.
  const auto fewest = [&] {
    return found.faces.size() < 2 ? kFewestOnSide : kFewestOnCornerSide;
  };
  while (found.faces.size() < 3 && rest.size() >= fewest()) {
    std::rotate(rest.begin(), rest.begin() + largest_group(rest, normals), rest.end());
    std::vector<Index> group = same_side(rest, normals);
    rest = without(rest, group);
    std::vector<Index> side = side_of_first(samples, std::move(group), normals, oriented);
    if (side.size() < fewest()) break;
    LocalQuadric face = planes == FacePlanes::Fitted ? face_fit(samples, side, noise)
                                                     : normal_plane(samples, side, normals);
    if (!face.valid || !std::all_of(found.faces.begin(), found.faces.end(),
                                    [&](const LocalQuadric& q) { return apart(q, face); }))
      continue;
    found.members.push_back(std::move(side));
    found.faces.push_back(std::move(face));
  }
  // Three faces whose normals nearly share a plane meet far off or
  // nowhere: the two largest make an edge.
  const auto& f = found.faces;
  if (f.size() == 3 &&
      std::abs(f[0].frame.col(0).dot(f[1].frame.col(0).cross(f[2].frame.col(0)))) <
          kCornerVolume) {
    found.members.pop_back();
    found.faces.pop_back();
  }
  return found;
}

// Most samples lie on one face: too few neighbours turn away for a second
// side, and the search for sides is not worth its k^2 comparisons.
bool turns_away(const std::vector<Index>& nearest, const std::vector<Point>& normals) {
  const Point& own = normals[nearest[0]];
  const auto turned = std::count_if(nearest.begin(), nearest.end(), [&](Index j) {
    return std::abs(own.dot(normals[j])) < kSideCos;
  });
  return std::size_t(turned) >= kFewestOnCornerSide;
}

// The points of `proposed` (point, least distance to keep), in order,
// each kept unless within its distance of one kept before it.
std::vector<Point> thinned(const std::vector<std::pair<Point, double>>& proposed) {
  if (proposed.empty()) return {};
  // A hash grid of the kept points, cells the size of the median distance.
  std::vector<double> gaps;
  for (const auto& entry : proposed) gaps.push_back(entry.second);
  std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
  const double cell = gaps[gaps.size() / 2];
  if (!(cell > 0)) return {};
  using Cell = Eigen::Matrix<std::int64_t, 3, 1>;
  const auto key = [](const Cell& c) {
    return (c.x() * 73856093) ^ (c.y() * 19349663) ^ (c.z() * 83492791);
  };
  std::unordered_multimap<std::int64_t, std::size_t> grid;
  std::vector<Point> kept;
  for (const auto& [point, gap] : proposed) {
    const Cell centre = (point / cell).array().floor().cast<std::int64_t>();
    const std::int64_t span = std::min<std::int64_t>(std::ceil(gap / cell), kMostCellsAway);
    bool clear = true;
    for (std::int64_t dx = -span; dx <= span && clear; ++dx)
      for (std::int64_t dy = -span; dy <= span && clear; ++dy)
        for (std::int64_t dz = -span; dz <= span && clear; ++dz) {
          const auto range = grid.equal_range(key(centre + Cell(dx, dy, dz)));
          for (auto it = range.first; it != range.second && clear; ++it)
            clear = (kept[it->second] - point).norm() >= gap;
        }
    if (!clear) continue;
    grid.emplace(key(centre), kept.size());
    kept.push_back(point);
  }
  return kept;
}

}  // namespace

std::optional<EdgeProposal> edge_point(const std::vector<Point>& samples,
                                       const std::vector<Index>& nearest,
                                       const std::vector<Point>& normals,
                                       const std::vector<Point>& oriented, Search* wider,
                                       SampleNoise noise, Search search) {
  if (wider) *wider = Search::Near;
  if (!turns_away(nearest, normals)) return std::nullopt;
  const bool rounded = search == Search::RoundedCorner;
  const Sides found = sides_of(samples, nearest, normals, oriented, FacePlanes::Fitted,
                               rounded ? SampleNoise::OnFaces : noise);
  const auto& faces = found.faces;
  if (faces.size() < (rounded ? 3u : 2u)) return std::nullopt;
  const Point& p = samples[nearest[0]];
  const double own_spacing = spacing(samples, nearest),
               reach = (rounded ? kWideReach : kEdgeReach) * own_spacing;
  const std::optional<Point> meeting = meeting_point(faces, p, faces[0].scale);
  if (!meeting || (*meeting - p).norm() > reach) return std::nullopt;
  for (std::size_t s = 1; s < faces.size(); ++s)
    if (nearest_distance(samples, found.members[s], *meeting) > reach) return std::nullopt;
  for (const LocalQuadric& face : faces)
    if (face.rms_residual > kMostFaceResidual * own_spacing) {
      if (wider) *wider = Search::RoundedCorner;
      return std::nullopt;
    }
  if (faces.size() == 2) {
    const Point along = faces[0].frame.col(0).cross(faces[1].frame.col(0)).normalized();
    for (const auto& side : found.members)
      if (!edge_goes_on(samples, side, *meeting, along, kEdgeAhead * own_spacing)) {
        if (wider) *wider = Search::PastEdgeEnd;
        return std::nullopt;
      }
  }
  EdgeProposal proposal{*meeting, faces.size() == 3, {}};
  if (proposal.corner) proposal.edges = corner_edges(samples, found.members, faces, *meeting);
  return proposal;
}

Point within_edges(const std::vector<Point>& samples, const std::vector<Index>& nearest,
                   const std::vector<Point>& normals, const std::vector<Point>& oriented,
                   const Point& q) {
  if (!turns_away(nearest, normals)) return q;
  const Sides found = sides_of(samples, nearest, normals, oriented, FacePlanes::ByNormals);
  const std::size_t count = found.faces.size();
  if (count < 2) return q;
  std::vector<LocalQuadric> onto;
  bool beyond = false;
  for (std::size_t k = 0; k < count; ++k) {
    const auto& members = found.members[k];
    const LocalQuadric& face = found.faces[k];
    if (std::find(members.begin(), members.end(), nearest[0]) != members.end()) {
      onto.push_back(face);
      continue;
    }
    // Up is away from the other sides' samples: at a convex edge and at a
    // concave one alike, the surface next to the edge lies on or below
    // every face's plane.
    const Point n = face.frame.col(0);
    double others = 0;
    for (std::size_t m = 0; m < count; ++m)
      if (m != k)
        for (Index j : found.members[m]) others += (samples[j] - face.centre).dot(n);
    const double height = (q - face.centre).dot(n);
    if ((others < 0 ? height : -height) > 0) {
      onto.push_back(face);
      beyond = true;
    }
  }
  if (!beyond) return q;
  const std::optional<Point> meeting = meeting_point(onto, q, found.faces[0].scale);
  if (!meeting || (*meeting - q).norm() > kEdgeReach * spacing(samples, nearest)) return q;
  return *meeting;
}

std::vector<Point> spaced_edge_points(const std::vector<Point>& samples,
                                      const std::vector<std::vector<Index>>& nearest,
                                      const std::vector<std::optional<EdgeProposal>>& candidates) {
  std::vector<std::pair<Point, double>> proposed;  // point, least distance to keep
  // Corners first, with their edges' first points: an edge's point next to
  // a corner must not crowd it out.
  for (bool corners : {true, false})
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      if (!candidates[i] || candidates[i]->corner != corners) continue;
      const double own = spacing(samples, nearest[i]);
      const Point& at = candidates[i]->point;
      if (corners || nearest_distance(samples, nearest[i], at) >= kSampleGap * own)
        proposed.emplace_back(at, kEdgeGap * own);
      if (!corners) continue;
      for (const Point& along : candidates[i]->edges)
        for (int step = 1; step <= kCornerSteps; ++step) {
          const Point laid = at + step * kEdgeGap * own * along;
          if (nearest_distance(samples, nearest[i], laid) <= kFanNear * own)
            proposed.emplace_back(laid, kEdgeGap * own);
        }
    }
  return thinned(proposed);
}

}  // namespace powercrust::internal
