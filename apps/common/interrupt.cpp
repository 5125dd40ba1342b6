// SPDX-License-Identifier: GPL-3.0-or-later
#include "interrupt.h"

#include <csignal>
#include <cstring>

#include "powercrust/mesh/atomic_file.h"

namespace powercrust::app {
namespace {

// Only lock-free atomics and a plain function pointer: a signal handler may
// do nothing else.
std::atomic<bool> g_library_running{false};
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free, "signal handlers need lock-free atomics");
using Handler = void (*)(int);
Handler g_cleanup_int = SIG_DFL, g_cleanup_term = SIG_DFL;

extern "C" void on_signal(int signal) {
  if (g_library_running.load() && !g_interrupted.exchange(true)) return;
  const Handler cleanup = signal == SIGINT ? g_cleanup_int : g_cleanup_term;
  if (cleanup != SIG_DFL && cleanup != SIG_IGN) cleanup(signal);
  std::_Exit(130);
}

Handler install(int signal) {
  struct sigaction action, previous;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  ::sigaction(signal, &action, &previous);
  // Installed twice: keep chaining to the cleanup, not to ourselves.
  return previous.sa_handler == on_signal ? (signal == SIGINT ? g_cleanup_int : g_cleanup_term)
                                          : previous.sa_handler;
}

}  // namespace

void install_interrupt_handling() {
  mesh::install_interrupt_cleanup();
  g_cleanup_int = install(SIGINT);
  g_cleanup_term = install(SIGTERM);
}

void throw_if_interrupted() {
  if (g_interrupted.load()) throw Cancelled();
}

namespace detail {
void set_library_running(bool running) { g_library_running.store(running); }
}  // namespace detail

}  // namespace powercrust::app
