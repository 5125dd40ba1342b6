// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cstddef>
#include <vector>

#include "powercrust/scan/matches.h"

namespace powercrust::scan {

// Which scans overlap: neighbours[i] lists (ascending) the scans j != i such
// that at least `min_fraction` of i's samples (or of j's) have a match in
// the other within `rule`. Symmetric.
using OverlapGraph = std::vector<std::vector<std::size_t>>;

OverlapGraph find_overlaps(const ScanGeometry& scans,
                           const std::vector<std::vector<std::size_t>>& samples,
                           const MatchRule& rule, double min_fraction, unsigned threads = 0);

// The scans in breadth-first order from `anchor`, then any scans the anchor
// cannot reach (each of their components in turn). Aligning in this order
// lets every scan meet neighbours that were already aligned.
std::vector<std::size_t> breadth_first_order(const OverlapGraph& graph, std::size_t anchor);

// Whether every scan is reachable from `anchor`.
bool connected(const OverlapGraph& graph, std::size_t anchor);
// Per scan: reachable from `anchor` (the anchor itself included).
std::vector<bool> reachable(const OverlapGraph& graph, std::size_t anchor);

}  // namespace powercrust::scan
