// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A loop over [0, n) on the worker threads (Options::threads, capped by the
// ThreadLimit that reconstruct() holds), for bodies whose iterations write
// only their own slots: the result is the same for any thread count.
// The range runs in blocks of kLoopStride; between blocks the progress
// callback is called on the calling thread, so that a cancel (a throw from
// the callback, error.h) never leaves a worker thread.
#include <algorithm>
#include <cstddef>
#include <functional>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#endif

#include "internal/progress_ticker.h"

namespace powercrust::internal {

// body(i) for every i in [begin, end), in any order and on any thread.
template <class Body>
void parallel_range(std::size_t begin, std::size_t end, Body&& body) {
#ifdef CGAL_LINKED_WITH_TBB
  // Grains of 2048: the bodies here take 0.1-1 us, so a task is >= 0.2 ms.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(begin, end, 2048),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                    });
#else
  for (std::size_t i = begin; i != end; ++i) body(i);
#endif
}

// Sorts [first, last) by `less` on the worker threads. Not stable: with a
// strict total order (distinct keys) the result is the same for any
// thread count.
template <class Iterator, class Less>
void parallel_sort(Iterator first, Iterator last, Less less) {
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_sort(first, last, less);
#else
  std::sort(first, last, less);
#endif
}

// As parallel_range over [0, n), reporting through `ticker` between blocks.
template <class Body>
void parallel_blocks(std::size_t n, ProgressTicker& ticker, Body&& body) {
  for (std::size_t begin = 0; begin < n; begin += kLoopStride) {
    const std::size_t end = std::min(n, begin + kLoopStride);
    parallel_range(begin, end, body);
    ticker.steps(end - begin);
  }
}

// As parallel_range over [0, n), in blocks of `block`; after each block,
// fraction() hears the share done, mapped onto from..to.
template <class Body>
void parallel_blocks(std::size_t n, std::size_t block, double from, double to,
                     const std::function<void(double)>& fraction, Body&& body) {
  for (std::size_t begin = 0; begin < n; begin += block) {
    const std::size_t end = std::min(n, begin + block);
    parallel_range(begin, end, body);
    if (fraction) fraction(from + (to - from) * double(end) / double(n));
  }
}

}  // namespace powercrust::internal
