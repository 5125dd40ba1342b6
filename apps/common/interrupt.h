// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Ctrl-C (SIGINT) and SIGTERM in the apps. While the library runs (inside
// interruptible()), the first one only sets a flag: the progress callback
// (TerminalProgress) throws powercrust::Cancelled at the library's next
// check, within 0.5 s, and run_guarded prints "NAME: interrupted" and
// exits 130 after everything is unwound. At any other time (reading,
// writing: no output may be left half-written), or on a second signal, the
// handler of modules/mesh runs at once: it removes the temporary outputs and
// exits 130.
#include <atomic>

#include "powercrust/error.h"

namespace powercrust::app {

// Installs the handlers over mesh::install_interrupt_cleanup's, which they
// chain to. run_guarded calls it.
void install_interrupt_handling();

// For progress callbacks: throws Cancelled once a signal came in.
void throw_if_interrupted();

namespace detail {
void set_library_running(bool running);
}

// Runs work (a call into the library) with Ctrl-C cancelling it; also
// throws Cancelled if a signal came in just after the library's last check.
template <class Work>
auto interruptible(Work&& work) {
  struct Running {
    Running() { detail::set_library_running(true); }
    ~Running() { detail::set_library_running(false); }
  };
  auto result = [&] {
    const Running running;
    return work();
  }();
  throw_if_interrupted();
  return result;
}

}  // namespace powercrust::app
