// SPDX-License-Identifier: GPL-3.0-or-later
#include "allocator_tuning.h"

#include <cstdlib>
#include <cstring>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace powercrust::app {
namespace {

// Marks the re-executed process, so that it does not do it again.
constexpr const char* kTunedMark = "POWERCRUST_ALLOCATOR_TUNING";

// hugetlb=1: madvise(MADV_HUGEPAGE) on what malloc takes from the kernel.
// mmap_threshold and trim_threshold at their maximum: large arrays come
// from the heap and freed memory stays there for the next phase. top_pad:
// the heap grows 64 MB at a time, whole huge pages.
constexpr const char* kTunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=4294967295:"
    "glibc.malloc.trim_threshold=4294967295:glibc.malloc.top_pad=67108864";

}  // namespace

void tune_memory_allocator(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv(kTunedMark)) return;  // done already, or "0": turned off
  const char* user = std::getenv("GLIBC_TUNABLES");
  if (user && std::strstr(user, "glibc.malloc.hugetlb")) return;
  // The user's own tunables come last, so that theirs win.
  std::string tunables = kTunables;
  if (user && *user) tunables += std::string(":") + user;
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0 || setenv(kTunedMark, "1", 1) != 0)
    return;
  execv("/proc/self/exe", argv);
  // No /proc, or the exec was refused: go on as we are.
  if (user) setenv("GLIBC_TUNABLES", user, 1);
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

}  // namespace powercrust::app
