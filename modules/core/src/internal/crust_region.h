// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::internal {

// A part of the crust cut out to be worked on alone (a local repair would
// otherwise pay for the whole surface in every pass), and put back.
struct CrustRegion {
  Crust part;                          // the region's polygons, numbered on their own
  std::vector<Index> crust_vertex;     // part vertex -> crust vertex
  std::vector<std::uint8_t> in_region; // per crust polygon
  std::vector<std::array<Index, 2>> border;  // part edges with no part polygon on their other side
};

// The polygons up to `rings` steps (through shared corners) from the seeds.
CrustRegion cut_region(const Crust& crust, const std::vector<std::int64_t>& seeds, int rings);

// The worked-on part still meets the rest of the crust as the region did:
// each border edge in one polygon, the same way round, its corners where
// `written` (the part's corners as they were, as written) had them.
bool border_kept(const CrustRegion& region, const Crust& worked, const std::vector<Point>& written);

// The crust with the region replaced by `worked`, whose vertices are the
// part's (same numbers) and new ones after them; the polygons outside the
// region first, in their order, then those of `worked`. Unused vertices
// are dropped.
Crust put_back(const Crust& crust, const CrustRegion& region, const Crust& worked);

}  // namespace powercrust::internal
