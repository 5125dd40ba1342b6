// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scan steps' parallel loops: one task per scan or per scan pair, on up
// to `threads` worker threads (0: all cores; oneTBB, where CGAL was built
// with it, else one thread). Each body writes only its own slot and the
// caller combines the slots in index order, so the result is the same for
// any thread count. Progress is reported by the caller, between loops, on
// its own thread.
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "powercrust/options.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>
#include <tbb/task_arena.h>
#endif

namespace powercrust::scan {

#ifdef CGAL_LINKED_WITH_TBB
// The arena's threads for a cap of `threads` (0: all, worker_threads).
inline int arena_threads(unsigned threads) {
  const unsigned workers = worker_threads(threads);
  return workers > 0 ? static_cast<int>(workers) : tbb::task_arena::automatic;
}
#endif

// body(i) for every i in [0, n), in any order, on any thread.
template <class Body>
void for_each_index(std::size_t n, unsigned threads, Body&& body) {
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_arena arena(arena_threads(threads));
  arena.execute([&] {
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t i) { body(i); });
  });
#else
  (void)threads;
  for (std::size_t i = 0; i < n; ++i) body(i);
#endif
}

// {make(0), ..., make(n - 1)}, made side by side (for objects without a
// default constructor, such as a scan's tree or features).
template <class Make>
auto make_each(std::size_t n, unsigned threads, Make&& make) {
  using T = decltype(make(std::size_t(0)));
  std::vector<std::optional<T>> made(n);
  for_each_index(n, threads, [&](std::size_t i) { made[i].emplace(make(i)); });
  std::vector<T> out;
  out.reserve(n);
  for (auto& m : made) out.push_back(std::move(*m));
  return out;
}

// For i in [0, n): first(i) one at a time and in order (a step that shares
// state, such as std::rand's), then second(i, first's result) on any thread,
// then last(i, second's result) one at a time and in order. With more than
// one thread, second(i) runs while first(i + 1) does.
template <class First, class Second, class Last>
void ordered_pipeline(std::size_t n, unsigned threads, First&& first, Second&& second,
                      Last&& last) {
  using A = decltype(first(std::size_t(0)));
  using B = decltype(second(std::size_t(0), std::declval<A>()));
#ifdef CGAL_LINKED_WITH_TBB
  tbb::task_arena arena(arena_threads(threads));
  const std::size_t tokens = 2 * static_cast<std::size_t>(arena.max_concurrency());
  arena.execute([&] {
    std::size_t next = 0;
    tbb::parallel_pipeline(
        tokens,
        tbb::make_filter<void, std::pair<std::size_t, A>>(
            tbb::filter_mode::serial_in_order,
            [&](tbb::flow_control& control) {
              if (next == n) {
                control.stop();
                return std::pair<std::size_t, A>{};
              }
              const std::size_t i = next++;
              return std::pair<std::size_t, A>{i, first(i)};
            }) &
            tbb::make_filter<std::pair<std::size_t, A>, std::pair<std::size_t, B>>(
                tbb::filter_mode::parallel,
                [&](const std::pair<std::size_t, A>& in) {
                  return std::pair<std::size_t, B>{in.first, second(in.first, in.second)};
                }) &
            tbb::make_filter<std::pair<std::size_t, B>, void>(
                tbb::filter_mode::serial_in_order,
                [&](const std::pair<std::size_t, B>& in) { last(in.first, in.second); }));
  });
#else
  (void)threads;
  for (std::size_t i = 0; i < n; ++i) last(i, second(i, first(i)));
#endif
}

}  // namespace powercrust::scan
