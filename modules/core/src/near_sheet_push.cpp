// SPDX-License-Identifier: GPL-3.0-or-later
// The push that parts near sheets of the written crust (see the header):
// each near or barely crossing pair is moved apart along one axis, and the
// contacts are found again only for the triangles that moved.
#include "internal/near_sheet_push.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace powercrust::internal {
namespace {

// The axis along which a pair is moved apart, as tried in turn: that of
// their widest gap (widest_gap), then each triangle's normal. Near
// collinear edges of two sheets (coplanar samples put whole fans of the
// crust in one plane) give the widest gap along an edge's in-plane normal,
// where the move runs into the sheet's own neighbours: off the plane it
// does not.
enum class MoveAxis { kWidestGap, kNormalOfFirst, kNormalOfSecond };
constexpr MoveAxis kMoveAxes[] = {MoveAxis::kWidestGap, MoveAxis::kNormalOfFirst,
                                  MoveAxis::kNormalOfSecond};

// A unit normal of t, pointing from `other`'s side to t's (zero if flat).
Point normal_away(const std::array<Point, 3>& t, const std::array<Point, 3>& other) {
  Point n = (t[1] - t[0]).cross(t[2] - t[0]);
  if (!(n.norm() > 0)) return Point::Zero();
  n.normalize();
  const Point gap = (t[0] + t[1] + t[2] - other[0] - other[1] - other[2]) / 3;
  return gap.dot(n) < 0 ? Point(-n) : n;
}

// The move of each pair: its two triangles apart along the axis, each by
// half the distance, plus half the overlap where they cross by less than
// that. Along the widest gap's axis the gap grows by the whole distance,
// and with it the distance of the triangles.
std::vector<Point> pair_moves(const WrittenTriangles& w, const std::vector<TriangleIndexPair>& near,
                              double distance, MoveAxis along) {
  std::vector<Point> away(near.size());
  for (std::size_t i = 0; i < near.size(); ++i) {
    const auto [a, b] = near[i];
    std::array<Point, 3> ta, tb;
    for (int k = 0; k < 3; ++k) ta[k] = w.points[w.triangles[a][k]], tb[k] = w.points[w.triangles[b][k]];
    const WidestGap widest = widest_gap(ta, tb);
    const double overlap = widest.gap < 0 && -widest.gap < distance ? -widest.gap : 0;
    const Point axis = along == MoveAxis::kWidestGap       ? Point(widest.axis)
                       : along == MoveAxis::kNormalOfFirst ? normal_away(ta, tb)
                                                           : Point(-normal_away(tb, ta));
    away[i] = widest.gap > -INFINITY ? Point(axis * (distance + overlap) / 2) : Point::Zero();
  }
  return away;
}

// The crust's corners with the moves of the chosen pairs applied (a corner
// in several pairs moves by their sum, at most 1.5 times one move), as
// written.
std::vector<Point> moved_corners(const std::vector<Point>& vertices, const WrittenTriangles& w,
                                 const std::vector<TriangleIndexPair>& near, const std::vector<Point>& away,
                                 const std::vector<std::uint8_t>& chosen, const Written& as_written) {
  std::vector<Point> shift(vertices.size(), Point::Zero());
  double longest = 0;
  for (std::size_t i = 0; i < near.size(); ++i) {
    if (!chosen[i]) continue;
    longest = std::max(longest, away[i].norm());
    for (int k = 0; k < 3; ++k) shift[w.triangles[near[i].first][k]] += away[i], shift[w.triangles[near[i].second][k]] -= away[i];
  }
  std::vector<Point> out = vertices;
  for (std::size_t v = 0; v < out.size(); ++v) {
    const double length = shift[v].norm();
    if (length > 0) out[v] = as_written(out[v] + shift[v] * std::min(1.0, 1.5 * longest / length));
  }
  return out;
}

// Pairs whose moved corners are corners of a triangle in a new contact
// are moved no more.
void unchoose_contacts(const std::vector<TriangleIndexPair>& meet, const std::vector<TriangleIndexPair>& before,
                       const WrittenTriangles& w, const std::vector<TriangleIndexPair>& near,
                       std::vector<std::uint8_t>& chosen) {
  std::vector<std::uint8_t> in_contact(w.points.size(), 0);
  for (const TriangleIndexPair& p : meet)
    if (!std::binary_search(before.begin(), before.end(), p))
      for (std::uint32_t t : {p.first, p.second})
        for (Index v : w.triangles[t]) in_contact[v] = 1;
  for (std::size_t i = 0; i < near.size(); ++i)
    for (std::uint32_t t : {near[i].first, near[i].second})
      for (Index v : w.triangles[t])
        if (in_contact[v]) chosen[i] = 0;
}

bool share_a_corner(const WrittenTriangles& w, const TriangleIndexPair& p) {
  const auto& a = w.triangles[p.first];
  const auto& b = w.triangles[p.second];
  return std::any_of(a.begin(), a.end(), [&](Index v) { return std::find(b.begin(), b.end(), v) != b.end(); });
}

// The meeting and near pairs after some corners moved: the pairs before
// among unmoved triangles, and those of the moved triangles found anew.
std::pair<std::vector<TriangleIndexPair>, std::vector<TriangleIndexPair>> contacts_after_move(
    const WrittenTriangles& before, const WrittenTriangles& after, const std::vector<TriangleIndexPair>& meeting,
    const std::vector<TriangleIndexPair>& near, double clearance) {
  std::vector<std::uint8_t> moved(after.triangles.size(), 0);
  for (std::size_t t = 0; t < moved.size(); ++t)
    for (Index v : after.triangles[t]) moved[t] |= after.points[v] != before.points[v];
  std::vector<TriangleIndexPair> near_now;
  std::vector<TriangleIndexPair> meet_now =
      find_triangle_intersections(after.points, after.triangles, &moved, clearance, &near_now);
  const auto keep_unmoved = [&](const std::vector<TriangleIndexPair>& old, std::vector<TriangleIndexPair>& now) {
    for (const TriangleIndexPair& p : old)
      if (!moved[p.first] && !moved[p.second]) now.push_back(p);
    std::sort(now.begin(), now.end());
  };
  keep_unmoved(meeting, meet_now);
  keep_unmoved(near, near_now);
  return {std::move(meet_now), std::move(near_now)};
}

}  // namespace

void separate_near_sheets(Crust& crust, const Written& as_written, double clearance, Contacts& contacts) {
  for (Point& v : crust.vertices) v = as_written(v);
  WrittenTriangles w = std::move(contacts.written);
  std::vector<TriangleIndexPair> meeting = std::move(contacts.meeting), near = std::move(contacts.near);
  const double distance = 2 * clearance + 2 * as_written.step();
  for (int round = 0; round < 6; ++round) {
    std::vector<TriangleIndexPair> movable = near;
    for (const TriangleIndexPair& p : meeting)
      if (p.first != p.second && !share_a_corner(w, p)) movable.push_back(p);
    if (movable.empty()) break;
    std::vector<TriangleIndexPair> left, meet;
    bool helped = false;
    for (const MoveAxis along : kMoveAxes) {
      if (helped) break;
      const std::vector<Point> away = pair_moves(w, movable, distance, along);
      std::vector<std::uint8_t> chosen(movable.size(), 1);
      for (int attempt = 0; attempt < 3 && !helped; ++attempt) {
        WrittenTriangles trial = w;
        trial.points = moved_corners(crust.vertices, w, movable, away, chosen, as_written);
        std::tie(meet, left) = contacts_after_move(w, trial, meeting, near, clearance);
        const bool new_contact = std::any_of(meet.begin(), meet.end(), [&](const TriangleIndexPair& p) {
          return !std::binary_search(meeting.begin(), meeting.end(), p);
        });
        if (!new_contact && meet.size() + left.size() < meeting.size() + near.size()) {
          crust.vertices = trial.points, w = std::move(trial), helped = true;
          break;
        }
        unchoose_contacts(meet, meeting, w, movable, chosen);
      }
    }
    if (!helped) break;
    near = std::move(left), meeting = std::move(meet);
  }
  contacts = {std::move(w), std::move(meeting), std::move(near)};
}

}  // namespace powercrust::internal
