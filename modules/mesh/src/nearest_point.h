// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Distance from a query to the nearest of a fixed set of points, through a
// kd-tree (CGAL's, kept out of every header).
#include <memory>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::mesh::internal {

class NearestPoint {
 public:
  explicit NearestPoint(const std::vector<Point>& points);
  ~NearestPoint();
  NearestPoint(const NearestPoint&) = delete;
  NearestPoint& operator=(const NearestPoint&) = delete;

  // Euclidean distance to the nearest point; NaN if the set is empty.
  double distance(const Point& query) const;
  // distance() of every query, on `threads` worker threads (0: all); the
  // same values for any number.
  std::vector<double> distances(const std::vector<Point>& queries, unsigned threads) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace powercrust::mesh::internal
