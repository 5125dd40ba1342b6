// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Options::threads for CGAL's parallel algorithms (those called with
// CGAL::Parallel_if_available_tag, run by oneTBB when the build has it).
#include <memory>

#include "powercrust/options.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace powercrust::internal {

// Caps the worker threads while it lives; 0 leaves all hardware threads.
// A cap above the hardware's threads is lowered to it: oneTBB runs no more
// anyway, and warns on stderr when asked to (the library never prints).
class ThreadLimit {
 public:
  explicit ThreadLimit(unsigned threads) {
#ifdef CGAL_LINKED_WITH_TBB
    if (threads > 0)
      control_ = std::make_unique<tbb::global_control>(
          tbb::global_control::max_allowed_parallelism, worker_threads(threads));
#else
    (void)threads;
#endif
  }

 private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control_;
#endif
};

}  // namespace powercrust::internal
