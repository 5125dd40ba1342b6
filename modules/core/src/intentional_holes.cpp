// SPDX-License-Identifier: GPL-3.0-or-later
// §7.1 intentional holes. On a well-sampled surface an inner and an outer
// polar ball meet at a shallow angle (Lemma 3); where the data has a hole,
// inner balls bulge out through it and outer balls in, so the face between
// them intersects deeply. Such a face is left out when both balls are large
// compared with the sample spacing around them: small gaps still get filled.
#include <algorithm>

#include "internal/intentional_holes.h"

namespace powercrust::internal {

std::vector<double> pole_spacing(const PoleSet& poles) {
  std::vector<double> spacing(poles.size(), 0.0);
  for (std::size_t p = 0; p < poles.size(); ++p)
    for (std::int32_t s : poles.ball_samples[p])
      if (s != kNoPole) spacing[p] = std::max(spacing[p], poles.sample_spacing[s]);
  return spacing;
}

bool is_hole_face(const Point& c_in, double r_in, double spacing_in, const Point& c_out,
                  double r_out, double spacing_out, const Options& o) {
  const double d2 = (c_in - c_out).squaredNorm();
  const double w = (r_in * r_in + r_out * r_out - d2) / (2 * r_in * r_out);
  return w > o.hole_intersection_cos && r_in > o.hole_factor * spacing_in &&
         r_out > o.hole_factor * spacing_out;
}

}  // namespace powercrust::internal
