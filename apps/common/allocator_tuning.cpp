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

// Set by the user to turn the tuning off (any value), or by the app to
// mark its re-executed self (kReexecuted); the user's own GLIBC_TUNABLES
// waits in kUserTunables meanwhile.
constexpr const char* kSwitch = "POWERCRUST_ALLOCATOR_TUNING";
constexpr const char* kReexecuted = "re-executed";
constexpr const char* kUserTunables = "POWERCRUST_USER_GLIBC_TUNABLES";

// hugetlb=1: madvise(MADV_HUGEPAGE) on what malloc takes from the kernel.
// mmap_threshold and trim_threshold at their maximum: large arrays come
// from the heap and freed memory stays there for the next phase. top_pad:
// the heap grows 64 MB at a time, whole huge pages. arena_max=1: one heap
// for all threads; with one per thread, what the early triangulation's
// thread freed stayed in its heap, out of the others' reach (300k bumpy
// sphere on two threads: 483 MB peak, 355 MB with one heap, as fast).
constexpr const char* kTunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=4294967295:"
    "glibc.malloc.trim_threshold=4294967295:glibc.malloc.top_pad=67108864:"
    "glibc.malloc.arena_max=1";

#if defined(__linux__) && defined(__GLIBC__)
// In the re-executed app: glibc has read the tunables, so the environment
// goes back to the user's (what the app starts, a browser for --snapshot,
// gets theirs).
void restore_user_environment() {
  if (const char* user = std::getenv(kUserTunables)) {
    setenv("GLIBC_TUNABLES", user, 1);
    unsetenv(kUserTunables);
  } else {
    unsetenv("GLIBC_TUNABLES");
  }
  unsetenv(kSwitch);
}
#endif

}  // namespace

void tune_memory_allocator(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (const char* mark = std::getenv(kSwitch)) {
    if (std::strcmp(mark, kReexecuted) == 0) restore_user_environment();
    return;  // done, or turned off
  }
  const char* user = std::getenv("GLIBC_TUNABLES");
  if (user && std::strstr(user, "glibc.malloc.hugetlb")) return;  // the user's choice
  const std::string saved = user ? user : "";
  // The user's own tunables come last, so that theirs win.
  const std::string tunables = saved.empty() ? kTunables : std::string(kTunables) + ":" + saved;
  if (setenv("GLIBC_TUNABLES", tunables.c_str(), 1) != 0 || setenv(kSwitch, kReexecuted, 1) != 0 ||
      (user && setenv(kUserTunables, saved.c_str(), 1) != 0))
    return;
  execv("/proc/self/exe", argv);
  // No /proc, or the exec was refused: go on as we are.
  if (user) setenv("GLIBC_TUNABLES", saved.c_str(), 1);
  else unsetenv("GLIBC_TUNABLES");
  unsetenv(kSwitch);
  unsetenv(kUserTunables);
#else
  (void)argv;
#endif
}

}  // namespace powercrust::app
