// SPDX-License-Identifier: GPL-3.0-or-later
// The last step of the crust: make the surface as written out embedded.
// In exact arithmetic the boundary of a union of power cells cannot cross
// itself; rounded power vertices, welded clusters and the float coordinates
// of the output formats can make nearly flat or nearly touching faces do
// so. The test runs on exactly what is written (float coordinates, the fan
// triangulation of each polygon) with exact predicates.
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/repair_self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include "internal/crust_cleanup.h"
#include "internal/crust_region.h"
#include "internal/near_sheet_push.h"
#include "internal/parallel_blocks.h"
#include "internal/self_intersection_repair.h"
#include "internal/written_crust.h"

namespace powercrust::internal {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using Mesh = CGAL::Surface_mesh<P3>;
using Face = Mesh::Face_index;
using Halfedge = Mesh::Halfedge_index;
using VertexIndex = Mesh::Vertex_index;
using PolygonMap = Mesh::Property_map<Face, std::int64_t>;

P3 written_point(const Written& as_written, const P3& p) {
  const Point q = as_written(Point(p.x(), p.y(), p.z()));
  return P3(q.x(), q.y(), q.z());
}

// Twice the area over the squared longest edge: 0 for a flat triangle.
double shape_quality(const Point& a, const Point& b, const Point& c) {
  const double longest =
      std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return longest > 0 ? (b - a).cross(c - a).norm() / longest : 0.0;
}

// The corner whose fan has the best worst triangle: a polygon with several
// corners on one straight side fans into slivers from its other corners.
std::uint32_t best_fan_corner(const std::vector<Point>& p, const Index* c, std::uint32_t n) {
  std::uint32_t best = 0;
  double best_quality = -1;
  for (std::uint32_t s = 0; s < n && n > 3; ++s) {
    double worst = INFINITY;
    for (std::uint32_t k = 1; k + 1 < n; ++k)
      worst = std::min(worst, shape_quality(p[c[s]], p[c[(s + k) % n]], p[c[(s + k + 1) % n]]));
    if (worst > best_quality) best_quality = worst, best = s;
  }
  return best;
}

// Splits off the fan triangles (apex, v_k, v_k+1), apex = target(to_apex).
void fan_face(Mesh& mesh, Halfedge to_apex, std::uint32_t degree, std::int64_t polygon,
              PolygonMap& polygon_of) {
  for (std::uint32_t k = 0; k + 3 < degree; ++k) {
    const Halfedge h = CGAL::Euler::split_face(to_apex, mesh.next(mesh.next(to_apex)), mesh);
    polygon_of[mesh.face(h)] = polygon_of[mesh.face(mesh.opposite(h))] = polygon;
  }
}

// Each polygon starts at its best fan corner, as written out.
void rotate_to_fan_corners(Crust& crust) {
  parallel_range(0, crust.faces.size(), [&](std::size_t f) {
    Index* c = crust.faces.indices.data() + crust.faces.offsets[f];
    const std::uint32_t n = crust.faces.degree(f);
    std::rotate(c, c + best_fan_corner(crust.vertices, c, n), c + n);
  });
}

// The crust as a triangle mesh, each triangle tagged with its polygon;
// false if a polygon does not fit a manifold mesh (never for a cleaned
// crust). All polygons go in before any is split: a fan diagonal may join
// two corners that another polygon joins by an edge.
bool build_mesh(const Crust& crust, Mesh& mesh, PolygonMap& polygon_of) {
  for (const Point& v : crust.vertices) mesh.add_vertex(P3(v.x(), v.y(), v.z()));
  std::vector<VertexIndex> corners;
  std::vector<Face> faces;
  for (std::size_t f = 0; f < crust.faces.size(); ++f) {
    corners.clear();
    for (const Index* c = crust.faces.begin(f); c != crust.faces.end(f); ++c)
      corners.push_back(VertexIndex(*c));
    const Face face = mesh.add_face(corners);
    if (face == Mesh::null_face()) return false;
    polygon_of[face] = static_cast<std::int64_t>(f);
    faces.push_back(face);
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    // The halfedge into the polygon's first corner, its fan's apex.
    Halfedge to_apex = mesh.halfedge(faces[f]);
    while (mesh.target(to_apex) != VertexIndex(*crust.faces.begin(f))) to_apex = mesh.next(to_apex);
    fan_face(mesh, to_apex, crust.faces.degree(f), static_cast<std::int64_t>(f), polygon_of);
  }
  return true;
}

// The mesh's corners and points as they stand, to tell afterwards which
// triangles a repair changed.
struct MeshSnapshot {
  std::vector<P3> points;
  std::vector<std::array<VertexIndex, 3>> corners;  // per face slot
};

std::array<VertexIndex, 3> corners_of(const Mesh& mesh, Face f) {
  const Halfedge h = mesh.halfedge(f);
  return {mesh.source(h), mesh.target(h), mesh.target(mesh.next(h))};
}

MeshSnapshot snapshot(const Mesh& mesh) {
  MeshSnapshot s{{mesh.points().begin(), mesh.points().end()}, {}};
  s.corners.resize(mesh.number_of_faces() + mesh.number_of_removed_faces());
  for (Face f : mesh.faces()) s.corners[f] = corners_of(mesh, f);
  return s;
}

bool unchanged(const Mesh& mesh, Face f, const MeshSnapshot& before) {
  if (std::size_t(f) >= before.corners.size() || before.corners[f] != corners_of(mesh, f)) return false;
  for (VertexIndex v : before.corners[f])
    if (std::size_t(v) >= before.points.size() || mesh.point(v) != before.points[v]) return false;
  return true;
}

// The pairs of the mesh's triangles that cross or touch, found among the
// triangles changed since `before` and the suspects (all other pairs were
// clean then).
std::vector<std::pair<Face, Face>> bad_pairs(const Mesh& mesh, const MeshSnapshot& before,
                                             const std::vector<Face>& suspects) {
  std::vector<Point> points;
  points.reserve(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  for (const P3& p : mesh.points()) points.emplace_back(p.x(), p.y(), p.z());
  std::vector<Face> faces;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<std::uint8_t> suspect(mesh.number_of_faces() + mesh.number_of_removed_faces(), 0);
  for (Face f : suspects) suspect[f] = 1;
  std::vector<std::uint8_t> focus;
  for (Face f : mesh.faces()) {
    faces.push_back(f);
    const auto c = corners_of(mesh, f);
    triangles.push_back({Index(c[0]), Index(c[1]), Index(c[2])});
    focus.push_back(suspect[f] || !unchanged(mesh, f, before));
  }
  std::vector<std::pair<Face, Face>> pairs;
  for (const auto& [a, b] : find_triangle_intersections(points, triangles, &focus))
    pairs.emplace_back(faces[a], faces[b]);
  return pairs;
}

// The faces given and those up to rings faces away (by edges).
std::set<Face> region_around(const Mesh& mesh, std::vector<Face> front, int rings) {
  std::set<Face> region(front.begin(), front.end());
  for (int r = 0; r < rings; ++r) {
    std::vector<Face> next;
    for (Face f : front)
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        const Face g = mesh.face(mesh.opposite(h));
        if (g != Mesh::null_face() && region.insert(g).second) next.push_back(g);
      }
    front = std::move(next);
  }
  return region;
}

std::vector<Face> faces_of(const std::vector<std::pair<Face, Face>>& pairs) {
  std::vector<Face> faces;
  for (const auto& [a, b] : pairs) faces.push_back(a), faces.push_back(b);
  return faces;
}

void round_as_written(Mesh& mesh, const Written& as_written) {
  for (VertexIndex v : mesh.vertices()) mesh.point(v) = written_point(as_written, mesh.point(v));
}

// How hard a pass of CGAL's repair tries: its region grows this many
// steps, and may or may not cut a handle through a crossing.
struct PassEffort {
  int growth_steps;
  bool keep_genus;
  bool may_part = false;        // may leave the surface in more closed pieces
  bool reshape_slivers = false;  // first flips and collapses slivers around the pairs
  bool collapse_tiny = false;    // first collapses edges of a few float steps around them
  bool unfold = false;           // first flips an edge of faces folded over all their neighbours
};

// Two efforts that differ only in what they accept run the same pass.
bool same_pass(const PassEffort& a, const PassEffort& b) {
  return a.growth_steps == b.growth_steps && a.keep_genus == b.keep_genus &&
         a.reshape_slivers == b.reshape_slivers && a.collapse_tiny == b.collapse_tiny && a.unfold == b.unfold;
}

// Slivers: an angle over 175 degrees (a cap), or an edge over 100 times
// shorter than the longest (a needle). Coplanar samples leave polygons with
// nearly collinear corners; rounded to float, their fans fold over their
// neighbours at a shared corner, where CGAL's repair of crossings finds
// nothing to remove (two plates 0.04 apart, 25k samples: 4 such pairs).
constexpr double kCapCosine = -0.9962;
constexpr double kNeedleRatio = 100;

void drop_removed(const Mesh& mesh, std::vector<Face>& faces) {
  faces.erase(std::remove_if(faces.begin(), faces.end(), [&](Face f) { return mesh.is_removed(f); }),
              faces.end());
}

void reshape_slivers(Mesh& mesh, std::vector<Face>& faces) {
  PMP::experimental::remove_almost_degenerate_faces(region_around(mesh, faces, 1), mesh, kCapCosine,
                                                    kNeedleRatio, 0.0);
  drop_removed(mesh, faces);
}

// Edges shorter than `limit` on the faces and a ring around them, shortest
// first, each to its midpoint where that keeps the surface a manifold
// (CGAL's link condition); at most kMostCollapses a pass. Sheets tangled
// within a few float steps (Berger dc: seven corners within 1.5e-7 of the
// diagonal, two edges 2e-8 apart) can neither be welded as one nor pushed
// apart; edge by edge they merge. Each collapse moves two corners, and
// with no cap the folds they make cost more than the pass repairs (a noisy
// sphere: 2 pairs left where 64 a pass leave none).
constexpr int kMostCollapses = 64;

double length_of(const Mesh& mesh, Mesh::Edge_index e) {
  const Halfedge h = mesh.halfedge(e);
  return std::sqrt(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h))));
}

void collapse_tiny_edges(Mesh& mesh, std::vector<Face>& faces, double limit) {
  int collapses = 0;
  for (bool collapsed = true; collapsed;) {
    collapsed = false;
    std::vector<std::pair<double, Mesh::Edge_index>> tiny;
    for (Face f : region_around(mesh, faces, 1))
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
        if (const double length = length_of(mesh, mesh.edge(h)); length < limit)
          tiny.emplace_back(length, mesh.edge(h));
    std::sort(tiny.begin(), tiny.end());
    tiny.erase(std::unique(tiny.begin(), tiny.end()), tiny.end());
    for (std::size_t k = 0; k < tiny.size() && collapses < kMostCollapses; ++k) {
      const Mesh::Edge_index e = tiny[k].second;
      if (mesh.is_removed(e) || length_of(mesh, e) >= limit || !CGAL::Euler::does_satisfy_link_condition(e, mesh))
        continue;
      const Halfedge h = mesh.halfedge(e);
      const P3 middle = CGAL::midpoint(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
      mesh.point(CGAL::Euler::collapse_edge(e, mesh)) = middle;
      collapsed = ++collapses < kMostCollapses;
    }
    drop_removed(mesh, faces);
  }
}

// A face whose normal is over 150 degrees from each neighbour's is a fold
// of the surface onto itself (CGAL's fills make them: a noisy sphere kept
// two parts of one sheet 9e-10 apart across one, and every push opened
// the fold through its own hinge; collapsing its shortest edge made 7
// crossings).
constexpr double kFoldCosine = -0.866;

bool folded(const Mesh& mesh, Face f) {
  const K::Vector_3 n = PMP::compute_face_normal(f, mesh);
  for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
    const Face g = mesh.face(mesh.opposite(h));
    if (g == Mesh::null_face() || n * PMP::compute_face_normal(g, mesh) > kFoldCosine) return false;
  }
  return true;
}

bool edge_exists(const Mesh& mesh, VertexIndex a, VertexIndex b) {
  for (Halfedge h : CGAL::halfedges_around_target(a, mesh))
    if (mesh.source(h) == b) return true;
  return false;
}

// Flips an edge of each fold in the region (one that no face has yet)
// where neither new face is a fold.
void flip_folds(Mesh& mesh, std::vector<Face>& faces) {
  for (Face f : region_around(mesh, faces, 2)) {
    if (mesh.is_removed(f) || !folded(mesh, f)) continue;
    const Halfedge first = mesh.halfedge(f);
    for (const Halfedge h : {first, mesh.next(first), mesh.prev(first)}) {  // before any flip
      const Halfedge o = mesh.opposite(h);
      if (mesh.is_border(o)) continue;
      const VertexIndex p = mesh.target(mesh.next(h)), q = mesh.target(mesh.next(o));
      if (p == q || edge_exists(mesh, p, q)) continue;
      CGAL::Euler::flip_edge(h, mesh);
      if (!folded(mesh, mesh.face(h)) && !folded(mesh, mesh.face(o))) break;
      CGAL::Euler::flip_edge(h, mesh);  // back
    }
  }
}

// One pass of CGAL's repair around the faces (after reshaping slivers or
// collapsing tiny edges there, if the effort says so), then back to float;
// the pairs left, found among the triangles the pass changed.
std::vector<std::pair<Face, Face>> repair_pass(Mesh& mesh, const std::vector<Face>& faces, int rings,
                                               PassEffort effort, const MeshSnapshot& before,
                                               const Written& as_written) {
  std::vector<Face> around = faces;
  if (effort.reshape_slivers) reshape_slivers(mesh, around);
  if (effort.collapse_tiny) collapse_tiny_edges(mesh, around, 16 * as_written.step());
  if (effort.unfold) flip_folds(mesh, around);
  PMP::experimental::remove_self_intersections(
      region_around(mesh, around, rings), mesh,
      CGAL::parameters::preserve_genus(effort.keep_genus).number_of_iterations(effort.growth_steps));
  round_as_written(mesh, as_written);
  return bad_pairs(mesh, before, faces);
}

std::size_t components(const Mesh& mesh) {
  std::vector<std::uint32_t> component(mesh.number_of_faces() + mesh.number_of_removed_faces());
  const auto map = CGAL::make_property_map(component);
  return PMP::connected_components(mesh, map);
}

// A pass that may cut handles may also cut pieces off the surface: closed
// bubbles of a few dozen faces where CGAL filled both sides of a cut
// (Happy Buddha: 11 of 24-38 faces beside 2 million, each with faces of the
// surface as it was). Those are removed, as stray pieces are: 1% of the
// faces is about 0.1% of the volume, Options::min_component's default. A
// pass that cut off anything larger (below `keep` pieces of 100 times its
// size) or left a piece open is to be undone: false. A pass that may part
// keeps every closed piece of over 1% of the largest one's faces.
bool drop_bubbles(Mesh& mesh, std::size_t keep, bool may_part) {
  std::vector<std::uint32_t> component(mesh.number_of_faces() + mesh.number_of_removed_faces());
  const auto map = CGAL::make_property_map(component);
  const std::size_t pieces = PMP::connected_components(mesh, map);
  if (pieces <= keep) return true;
  std::vector<std::size_t> faces(pieces, 0);
  std::vector<std::uint8_t> open(pieces, 0);
  for (Face f : mesh.faces()) {
    ++faces[component[f]];
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      open[component[f]] |= mesh.is_border(mesh.opposite(h));
  }
  std::vector<std::uint32_t> order(pieces);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return faces[a] > faces[b]; });
  // Bubbles are measured against the smallest piece kept, or when parting
  // against the largest.
  const std::size_t measure = may_part ? faces[order[0]] : keep > 0 ? faces[order[keep - 1]] : 0;
  std::vector<std::uint32_t> bubbles;
  for (std::size_t k = may_part ? 0 : keep; k < pieces; ++k) {
    const std::uint32_t b = order[k];
    if (open[b]) return false;
    if (faces[b] * 100 <= measure) bubbles.push_back(b);
    else if (!may_part) return false;
  }
  PMP::remove_connected_components(mesh, bubbles, map);
  return true;
}

// How hard the passes try, in turn: in a region, one growth step keeping
// the genus after the tiny edges around the pairs are collapsed (where a
// few dozen power vertices fall within float steps of one point, the
// clusters the weld had to leave are merged edge by edge first, or CGAL
// fills the knot with faces as long as the polygons around it: the Happy
// Buddha registered without its .conf kept 280 pairs, 4 with the collapse
// as a later pass, 0 with it first); on the whole surface, after that,
// three steps that may cut a handle through the crossing (Berger
// daratech: 91 pairs left otherwise), then three that keep it. Three
// steps that keep the genus took 15-31 s a pass where one that may cut
// cleared all in 0.6 s (two bunny scans placed by the pose search):
// cutting comes first. Then, in a region too, one
// step after reshaping the slivers around the pairs. Last, three that may
// leave the surface in more closed pieces: where the labeling joined two
// solids by thin bridges (two plates 0.04 apart at 20k samples, 10:1
// density), the cut parts them again, and a valid solid of two pieces is
// better than one that crosses itself. When the whole surface takes over
// from a region that helped, the one-step passes are done already.
// CGAL's pass first was the order before (the Buddha without its .conf:
// 4 pairs left that way); it stays as the fallback: a repair that leaves
// pairs runs again from the crust as found, CGAL first, and the better of
// the two is kept.
enum class Scope { kRegion, kWholeSurface, kWholeSurfaceAfterRegion, kTangles };
enum class TinyEdges { kCollapsedFirst, kLeftToCgal };

std::vector<PassEffort> efforts_for(Scope scope, TinyEdges tiny) {
  const bool collapse = tiny == TinyEdges::kCollapsedFirst;
  switch (scope) {
    case Scope::kRegion: return {{1, true, false, false, collapse}, {1, true, false, true}};
    case Scope::kWholeSurface:
      return {{1, true, false, false, collapse}, {3, false}, {3, true}, {1, true, false, true}, {3, false, true}};
    case Scope::kWholeSurfaceAfterRegion:
      return {{3, false}, {3, true}, {1, true, false, true}, {3, false, true}};
    case Scope::kTangles: return {{1, true, false, false, true, true}};
  }
  return {};
}

// The first pass runs on the doubles (in floats it often fails: features
// a few float steps long have no room); then passes on the floats for what
// rounding made, on wider regions. A pass that leaves as many pairs as it
// met is undone, and the next one tries harder (efforts_for), the first
// pass too. Two undone passes of the last kind end the repair.
EmbeddingCounts repair(Mesh& mesh, const std::vector<Face>& bad_faces, std::size_t pairs_found,
                       const Written& as_written, Scope scope, TinyEdges tiny) {
  const std::vector<PassEffort> efforts = efforts_for(scope, tiny);
  const bool region = scope == Scope::kRegion || scope == Scope::kTangles;
  const std::size_t components_before = region ? 0 : components(mesh);
  // A pass helped if it left fewer pairs and, if it may cut, cut off no
  // more than bubbles (dropped); the pairs of dropped faces go with them.
  const auto helped = [&](std::vector<std::pair<Face, Face>>& left, std::size_t met, const PassEffort& effort) {
    if (left.size() >= met || !(effort.keep_genus || drop_bubbles(mesh, components_before, effort.may_part)))
      return false;
    left.erase(std::remove_if(left.begin(), left.end(),
                              [&](const auto& p) { return mesh.is_removed(p.first) || mesh.is_removed(p.second); }),
               left.end());
    return true;
  };
  EmbeddingCounts counts{pairs_found, pairs_found, 0};
  MeshSnapshot before = snapshot(mesh);
  for (P3& p : before.points) p = written_point(as_written, p);
  const Mesh original = mesh;
  const std::size_t last_effort = efforts.size() - 1;
  std::size_t effort = 0;
  std::vector<std::pair<Face, Face>> pairs;
  // A pass that an effort after it repeats is kept for it (on the whole
  // Happy Buddha a pass took 10 s); a pass that fails leaves the mesh as it
  // made it.
  std::optional<std::pair<Mesh, std::vector<std::pair<Face, Face>>>> kept;
  std::size_t kept_effort = 0;
  for (;; ++effort) {
    if (kept && same_pass(efforts[kept_effort], efforts[effort])) std::tie(mesh, pairs) = *kept;
    else pairs = repair_pass(mesh, bad_faces, 2, efforts[effort], before, as_written);
    if (helped(pairs, pairs_found, efforts[effort])) break;
    const auto repeated = [&](const PassEffort& later) { return same_pass(later, efforts[effort]); };
    if (std::any_of(efforts.begin() + effort + 1, efforts.end(), repeated))
      kept.emplace(std::move(mesh), pairs), kept_effort = effort;
    mesh = original;
    if (effort == last_effort) {  // undone: the crust as it was, as written
      round_as_written(mesh, as_written);
      return counts;
    }
  }
  for (int round = 0, stalls = 0; round < 10 && !pairs.empty(); ++round) {
    const Mesh kept = mesh;
    std::vector<std::pair<Face, Face>> left =
        repair_pass(mesh, faces_of(pairs), 2 + 2 * (round % 4), efforts[effort], snapshot(mesh), as_written);
    if (helped(left, pairs.size(), efforts[effort])) {
      pairs = std::move(left);
      continue;
    }
    mesh = kept;
    if (effort == last_effort && ++stalls == 2) break;
    effort = std::min(effort + 1, last_effort);
  }
  counts.pairs_left = pairs.size();
  return counts;
}

std::array<Index, 3> triangle_corners(const Mesh& mesh, Face f) {
  const Halfedge h = mesh.halfedge(f);
  return {Index(mesh.target(mesh.prev(h))), Index(mesh.target(h)),
          Index(mesh.target(mesh.next(h)))};
}

// Faces the repair made get the poles of a face next to them.
void tag_new_faces(const Mesh& mesh, PolygonMap& polygon_of) {
  std::deque<Face> untagged;
  for (Face f : mesh.faces())
    if (polygon_of[f] < 0) untagged.push_back(f);
  for (std::size_t stall = 0; !untagged.empty() && stall <= untagged.size(); ++stall) {
    const Face f = untagged.front();
    untagged.pop_front();
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Face g = mesh.face(mesh.opposite(h));
      if (g != Mesh::null_face() && polygon_of[g] >= 0) polygon_of[f] = polygon_of[g];
    }
    if (polygon_of[f] >= 0) stall = 0;
    else untagged.push_back(f);
  }
}

// Each polygon's fan triangles as built: polygon p has faces
// [first[p], first[p + 1]) of face and corners.
struct Fans {
  std::vector<std::uint32_t> first;
  std::vector<Face> face;
  std::vector<std::array<Index, 3>> corners;
};

Fans record_fans(const Mesh& mesh, const PolygonMap& polygon_of, std::size_t polygons) {
  Fans fans;
  fans.first.assign(polygons + 1, 0);
  for (Face f : mesh.faces()) ++fans.first[polygon_of[f] + 1];
  for (std::size_t p = 0; p < polygons; ++p) fans.first[p + 1] += fans.first[p];
  std::vector<std::uint32_t> next(fans.first.begin(), fans.first.end() - 1);
  fans.face.resize(fans.first.back());
  fans.corners.resize(fans.first.back());
  for (Face f : mesh.faces()) {
    const std::uint32_t slot = next[polygon_of[f]]++;
    fans.face[slot] = f;
    fans.corners[slot] = triangle_corners(mesh, f);
  }
  return fans;
}

bool same_triangle(std::array<Index, 3> a, const std::array<Index, 3>& b) {
  for (int r = 0; r < 3; ++r, std::rotate(a.begin(), a.begin() + 1, a.end()))
    if (a == b) return true;
  return false;
}

// Per polygon: its fan is still in the mesh, on vertices the repair left
// where they were.
std::vector<std::uint8_t> whole_polygons(const Crust& before, const Mesh& mesh, const Fans& fans,
                                         const Written& as_written) {
  std::vector<std::uint8_t> moved(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 1);
  for (VertexIndex v : mesh.vertices())
    if (std::size_t(v) < before.vertices.size()) {
      const Point p = as_written(before.vertices[v]);
      moved[v] = mesh.point(v) != P3(p.x(), p.y(), p.z());
    }
  std::vector<std::uint8_t> whole(before.faces.size(), 1);
  for (std::size_t p = 0; p < before.faces.size(); ++p) {
    for (std::uint32_t t = fans.first[p]; t < fans.first[p + 1] && whole[p]; ++t) {
      const Face f = fans.face[t];
      whole[p] = !mesh.is_removed(f) && same_triangle(triangle_corners(mesh, f), fans.corners[t]);
    }
    for (const Index* c = before.faces.begin(p); c != before.faces.end(p) && whole[p]; ++c)
      whole[p] = !moved[*c];
  }
  return whole;
}

// Polygons untouched by the repair are kept whole; every other face of the
// mesh is written as a triangle with the poles of its polygon (or, if the
// repair made it, of a face next to it).
Crust crust_from_mesh(const Crust& before, const Mesh& mesh, PolygonMap& polygon_of,
                      const Fans& fans, const Written& as_written, EmbeddingCounts& counts) {
  // The mesh's vertex numbers are kept (for putting a region back); unused
  // ones go with the region's.
  const std::vector<std::uint8_t> whole = whole_polygons(before, mesh, fans, as_written);
  std::vector<std::uint8_t> in_whole(mesh.number_of_faces() + mesh.number_of_removed_faces(), 0);
  Crust out;
  for (VertexIndex v : mesh.vertices()) {
    if (out.vertices.size() <= std::size_t(v)) out.vertices.resize(std::size_t(v) + 1);
    out.vertices[v] = Point(mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z());
  }
  for (std::size_t p = 0; p < before.faces.size(); ++p) {
    counts.faces_retriangulated += !whole[p];
    if (!whole[p]) continue;
    for (std::uint32_t t = fans.first[p]; t < fans.first[p + 1]; ++t) in_whole[fans.face[t]] = 1;
    out.faces.add(before.faces.begin(p), before.faces.end(p));
    out.inner_pole.push_back(before.inner_pole[p]);
    out.outer_pole.push_back(before.outer_pole[p]);
  }
  tag_new_faces(mesh, polygon_of);
  for (Face f : mesh.faces()) {
    if (in_whole[f]) continue;
    const auto t = triangle_corners(mesh, f);
    out.faces.add(t.data(), t.data() + 3);
    out.inner_pole.push_back(before.inner_pole[polygon_of[f]]);
    out.outer_pole.push_back(before.outer_pole[polygon_of[f]]);
  }
  return out;
}

struct PairsLeft {
  std::size_t meeting = 0, near = 0;
};

// CGAL's repair on a part of the crust, as a triangle mesh; false if the
// mesh could not be built or the repair reached the part's border.
bool repair_part(const CrustRegion& region, const std::vector<std::int64_t>& bad_polygons, Scope scope,
                 TinyEdges tiny, std::size_t pairs_found, const Written& as_written, Crust& worked,
                 EmbeddingCounts& counts) {
  const Crust& part = region.part;
  Mesh mesh;
  PolygonMap polygon_of = mesh.add_property_map<Face, std::int64_t>("f:polygon", -1).first;
  if (!build_mesh(part, mesh, polygon_of)) return false;
  const Fans fans = record_fans(mesh, polygon_of, part.faces.size());
  std::vector<Face> bad_faces;
  for (std::int64_t p : bad_polygons)
    for (std::uint32_t t = fans.first[p]; t < fans.first[p + 1]; ++t) bad_faces.push_back(fans.face[t]);
  counts = repair(mesh, bad_faces, pairs_found, as_written, scope, tiny);
  polygon_of = mesh.property_map<Face, std::int64_t>("f:polygon").first;  // the mesh may be a copy
  worked = crust_from_mesh(part, mesh, polygon_of, fans, as_written, counts);
  std::vector<Point> written(part.vertices.size());
  for (std::size_t v = 0; v < written.size(); ++v) written[v] = as_written(part.vertices[v]);
  return border_kept(region, worked, written);
}

// CGAL's repair on the polygons up to `rings` around the bad ones, put
// back into the crust; false, and the crust as it was, if the repair
// could not run or reached the region's border.
bool repair_around(Crust& crust, const std::vector<std::int64_t>& bad_polygons, int rings, Scope scope,
                   TinyEdges tiny, std::size_t pairs_found, const Written& as_written, EmbeddingCounts& counts) {
  const CrustRegion region = cut_region(crust, bad_polygons, rings);
  std::vector<std::int64_t> part_polygon(crust.faces.size(), -1), bad_in_part;
  for (std::size_t f = 0, n = 0; f < crust.faces.size(); ++f)
    if (region.in_region[f]) part_polygon[f] = std::int64_t(n++);
  for (std::int64_t p : bad_polygons) bad_in_part.push_back(part_polygon[p]);
  Crust worked;
  EmbeddingCounts part_counts;
  if (!repair_part(region, bad_in_part, scope, tiny, pairs_found, as_written, worked, part_counts)) return false;
  crust = put_back(crust, region, worked);
  counts = part_counts;
  return true;
}

// The repair on the polygons up to 16 rings around the crossing ones
// (passes grow at most 8 rings and 3 steps), so that its passes pay for a
// small mesh. On all that is connected to them if it reached the border,
// or after it if pairs are left: cutting a handle needs the whole surface
// (in a part, a handle through the border is none, and CGAL's cuts go
// wrong: Berger daratech keeps 91 pairs). The crust as written on return.
EmbeddingCounts repair_crossings(Crust& crust, const Contacts& found, const std::vector<std::int64_t>& bad_polygons,
                                 const Written& as_written, double clearance, TinyEdges tiny) {
  constexpr int kAll = std::numeric_limits<int>::max();
  const std::size_t pairs_found = found.meeting.size();
  EmbeddingCounts counts{pairs_found, pairs_found, 0};
  if (!repair_around(crust, bad_polygons, 16, Scope::kRegion, tiny, pairs_found, as_written, counts)) {
    repair_around(crust, bad_polygons, kAll, Scope::kWholeSurface, tiny, pairs_found, as_written, counts);
  } else if (counts.pairs_left > 0 && counts.pairs_left < pairs_found) {
    // Pairs left after passes that helped (passes that all failed would
    // fail there too: two partial bunny scans): the whole surface goes on
    // from the region's work.
    const Contacts left = contacts_after_change(found, crust, as_written, clearance);
    EmbeddingCounts rest;
    counts.pairs_left = left.meeting.size();
    if (!left.meeting.empty() && repair_around(crust, polygons_not_embedded(left), kAll,
                                               Scope::kWholeSurfaceAfterRegion, tiny, left.meeting.size(),
                                               as_written, rest))
      counts.pairs_left = rest.pairs_left, counts.faces_retriangulated += rest.faces_retriangulated;
  }
  for (Point& v : crust.vertices) v = as_written(v);
  return counts;
}

// The repair of the contacts found (the crust as written on return).
EmbeddingCounts embed(Crust& crust, Contacts contacts, const Written& as_written, double clearance,
                      TinyEdges tiny) {
  const std::size_t pairs_found = contacts.meeting.size(), near_found = contacts.near.size();
  EmbeddingCounts counts{pairs_found, pairs_found, 0};
  // Crossings on more than 1 polygon in 50 are no local defect: CGAL's
  // regions would grow over the whole crust. It is reported as it is.
  // Pushing near sheets apart can leave crossings CGAL's repair clears
  // (two plates 0.04 apart at 200k samples: 45 pairs after the repair, 12
  // left by the push, none after a second round), so the two go round
  // again while that helps.
  PairsLeft left{contacts.meeting.size(), contacts.near.size()};
  bool untangled = false;
  for (int round = 0; round < 4; ++round) {
    const std::vector<std::int64_t> bad_polygons = polygons_not_embedded(contacts);
    if (!bad_polygons.empty() && bad_polygons.size() * 50 <= crust.faces.size()) {
      const EmbeddingCounts repaired = repair_crossings(crust, contacts, bad_polygons, as_written, clearance, tiny);
      counts.faces_retriangulated += repaired.faces_retriangulated;
      contacts = contacts_after_change(contacts, crust, as_written, clearance);
    }
    separate_near_sheets(crust, as_written, clearance, contacts);
    const PairsLeft now{contacts.meeting.size(), contacts.near.size()};
    const bool better = now.meeting + now.near < left.meeting + left.near;
    left = now;
    // Only near pairs left: the push could not part them, and merging
    // their tiny edges is tried once; crossings left: again while it helps.
    const bool only_near = now.meeting == 0;
    if (now.near + now.meeting == 0 || (only_near ? untangled : !better)) break;
    if (only_near) {
      untangled = true;
      EmbeddingCounts merged;
      if (repair_around(crust, polygons_of(contacts.written, contacts.near), 2, Scope::kTangles, tiny,
                        contacts.near.size(), as_written, merged))
        counts.faces_retriangulated += merged.faces_retriangulated;
      contacts = contacts_after_change(contacts, crust, as_written, clearance);
    }
  }
  counts.pairs_found += near_found;
  counts.pairs_left = left.meeting + left.near;
  return counts;
}

}  // namespace

EmbeddingCounts make_crust_embedded(Crust& crust, const ProgressCallback& progress) {
  rotate_to_fan_corners(crust);
  const Written as_written(crust.vertices);
  const double clearance = clearance_of(crust.vertices);
  Contacts contacts = contacts_as_written(crust, as_written, clearance);
  if (contacts.meeting.empty() && contacts.near.empty()) {  // the polygons stand as they are, as written
    for (Point& v : crust.vertices) v = as_written(v);
    return {};
  }
  if (progress) progress(Phase::Crust, 0.995);
  Crust second = crust;
  const Contacts found = contacts;
  const EmbeddingCounts first = embed(crust, std::move(contacts), as_written, clearance, TinyEdges::kCollapsedFirst);
  if (first.pairs_left == 0) return first;
  const EmbeddingCounts other = embed(second, found, as_written, clearance, TinyEdges::kLeftToCgal);
  if (other.pairs_left >= first.pairs_left) return first;
  crust = std::move(second);
  return other;
}

}  // namespace powercrust::internal
