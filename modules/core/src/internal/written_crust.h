// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The crust as the output formats hold it (float corners, each polygon
// fanned from its first corner), and the pairs of its triangles that meet
// or nearly meet: what the crust repair works on.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "internal/triangle_intersections.h"
#include "powercrust/result.h"

namespace powercrust::internal {

// Float, when every coordinate fits; the doubles otherwise. (The float
// goes through memory: GCC 12 at -O3 was seen to drop the round trip.)
inline double float_rounded(double x) {
  volatile float f = static_cast<float>(x);
  const double r = f;
  return std::isfinite(r) ? r : x;
}

// The coordinates as the output formats hold them: float, unless float
// would crush the shape (a float step above 1e-6 of its diagonal, as far
// from the origin); then the doubles stay, and so does this check on them.
class Written {
 public:
  explicit Written(const std::vector<Point>& vertices);
  Point operator()(const Point& p) const {
    return floats_ ? Point(float_rounded(p.x()), float_rounded(p.y()), float_rounded(p.z())) : p;
  }
  // The longest step between two written coordinates (0 for doubles).
  double step() const { return floats_ ? step_ : 0.0; }

 private:
  bool floats_ = true;
  double step_ = 0;
};

// The crust's triangles as written: float corners, each polygon's fan.
struct WrittenTriangles {
  std::vector<Point> points;
  std::vector<std::array<Index, 3>> triangles;
  std::vector<std::int64_t> polygon_of;
};
WrittenTriangles written_triangles(const Crust& crust, const Written& as_written);

// Sheets of the surface closer than this are pushed apart: 2e-9 of the
// diagonal, twice the tolerance of the project's evaluation tools for
// touching triangles (below a float step for coordinates far out).
double clearance_of(const std::vector<Point>& vertices);

// The crust's triangles as written, and those of its pairs that meet or
// are near (closer than the clearance, not touching).
struct Contacts {
  WrittenTriangles written;
  std::vector<TriangleIndexPair> meeting, near;
};
Contacts contacts_as_written(const Crust& crust, const Written& as_written, double clearance);

// The same, found from the contacts before a repair changed a part of the
// crust: on the Happy Buddha's 1.7 million triangles a check of the whole
// took 2.8 s, and the repair checked it again after every step.
Contacts contacts_after_change(const Contacts& before, const Crust& crust, const Written& as_written,
                               double clearance);

// The polygons with a triangle in one of the pairs.
std::vector<std::int64_t> polygons_of(const WrittenTriangles& w, const std::vector<TriangleIndexPair>& pairs);

// The polygons with a triangle in a meeting pair.
inline std::vector<std::int64_t> polygons_not_embedded(const Contacts& c) {
  return polygons_of(c.written, c.meeting);
}

}  // namespace powercrust::internal
