// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <numeric>
#include <string>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "internal/prepared_samples.h"
#include "powercrust/error.h"

namespace powercrust::internal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

void require_finite(const std::vector<Point>& points) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!points[i].allFinite())
      throw Error("point " + std::to_string(i) + " has a NaN or infinite coordinate");
}

bool lexicographic_less(const Point& p, const Point& q) {
  return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
}

// Merges exact duplicates, keeping the order of first appearance.
void merge_duplicates(const std::vector<Point>& points, PreparedSamples& out) {
  std::vector<Index> order(points.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](Index a, Index b) { return lexicographic_less(points[a], points[b]); });
  std::vector<Index> representative(points.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const bool same = k > 0 && points[order[k]] == points[order[k - 1]];
    representative[order[k]] = same ? representative[order[k - 1]] : order[k];
  }
  std::vector<Index> sample_of(points.size(), 0);
  out.input_to_sample.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (representative[i] == i) {
      sample_of[i] = static_cast<Index>(out.samples.size());
      out.samples.push_back(points[i]);
    }
    out.input_to_sample[i] = sample_of[representative[i]];
  }
  out.duplicates = points.size() - out.samples.size();
}

K::Point_3 to_cgal(const Point& p) { return {p.x(), p.y(), p.z()}; }

// Exact test: some four samples span a tetrahedron.
bool spans_volume(const std::vector<Point>& s) {
  std::size_t i1 = 1;
  while (i1 < s.size() && s[i1] == s[0]) ++i1;
  std::size_t i2 = i1 + 1;
  while (i2 < s.size() && CGAL::collinear(to_cgal(s[0]), to_cgal(s[i1]), to_cgal(s[i2]))) ++i2;
  if (i2 >= s.size()) return false;
  for (std::size_t i = i2 + 1; i < s.size(); ++i)
    if (!CGAL::coplanar(to_cgal(s[0]), to_cgal(s[i1]), to_cgal(s[i2]), to_cgal(s[i]))) return true;
  return false;
}

}  // namespace

PreparedSamples prepare_samples(const std::vector<Point>& points) {
  require_finite(points);
  PreparedSamples out;
  merge_duplicates(points, out);
  if (out.samples.size() < 4)
    throw Error("need at least 4 distinct points, got " + std::to_string(out.samples.size()));
  if (!spans_volume(out.samples))
    throw Error("all " + std::to_string(out.samples.size()) +
                " distinct points lie on one plane: they bound no solid");
  for (const Point& p : out.samples) out.bounds.extend(p);
  return out;
}

}  // namespace powercrust::internal
