// SPDX-License-Identifier: GPL-3.0-or-later
#include "temp_registry.h"

#include <unistd.h>

#include <atomic>
#include <cstring>

namespace powercrust::mesh::internal {
namespace {

// Fixed storage: a signal handler may neither allocate nor lock, and may
// run while another thread registers a file. A slot's path is readable only
// while its state is kLive.
constexpr int kSlots = 64;
constexpr std::size_t kMaxPath = 4096;
enum State : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  char path[kMaxPath];
};
Slot g_slots[kSlots];

static_assert(std::atomic<int>::is_always_lock_free, "signal handlers need lock-free atomics");

}  // namespace

int register_temp(const std::string& path) {
  if (path.size() >= kMaxPath) return -1;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].state.store(kLive);
    return i;
  }
  return -1;
}

void unregister_temp(int slot) {
  if (slot >= 0 && slot < kSlots) g_slots[slot].state.store(kFree);
}

void remove_registered_temps() {
  for (Slot& slot : g_slots) {
    if (slot.state.load() == kLive) ::unlink(slot.path);
  }
}

}  // namespace powercrust::mesh::internal
