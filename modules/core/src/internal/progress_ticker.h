// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Progress from inside a long loop. A front end cancels a run by throwing
// powercrust::Cancelled from its progress callback, so the library must call
// it often: at least every 0.5 s of work at 1M points (error.h). A loop
// over millions of cells or points reports every `stride` steps through
// this; the exception then unwinds out of the loop like any other.
#include <cstddef>

#include "powercrust/progress.h"

namespace powercrust::internal {

class ProgressTicker {
 public:
  // Steps 0..total map onto fractions from..to of the phase; keep both
  // strictly inside (0, 1): 0 and 1 mark the phase's start and end, which
  // the caller reports itself.
  ProgressTicker(const ProgressCallback& progress, Phase phase, double from, double to,
                 std::size_t total, std::size_t stride)
      : progress_(progress), phase_(phase), from_(from), to_(to),
        total_(total > 0 ? total : 1), stride_(stride > 0 ? stride : 1) {}

  // One step done; every stride steps the callback hears of it.
  void step() {
    if (++done_ % stride_ == 0 && progress_)
      progress_(phase_, from_ + (to_ - from_) * double(done_) / double(total_));
  }

  // k steps done at once (a block of a parallel loop): one report if the
  // block crossed a stride boundary.
  void steps(std::size_t k) {
    const bool crossed = (done_ + k) / stride_ != done_ / stride_;
    done_ += k;
    if (crossed && progress_)
      progress_(phase_, from_ + (to_ - from_) * double(done_) / double(total_));
  }

 private:
  const ProgressCallback& progress_;
  Phase phase_;
  double from_, to_;
  std::size_t total_, stride_;
  std::size_t done_ = 0;
};

// Strides measured on a 1M-point ellipsoid (2 cores): Delaunay insertion
// runs at 70k-150k points per second (loaded or idle machine), the loops
// over cells at a few million cells per second; a report per stride costs
// nothing measurable.
constexpr std::size_t kInsertStride = 1u << 12;
constexpr std::size_t kLoopStride = 1u << 16;

}  // namespace powercrust::internal
