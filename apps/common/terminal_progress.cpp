// SPDX-License-Identifier: GPL-3.0-or-later
#include "terminal_progress.h"

#include <unistd.h>

#include <cstdio>

#include "interrupt.h"

namespace powercrust::app {

TerminalProgress::TerminalProgress(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr))) {}

// Also when quiet: Ctrl-C stops the library through this callback.
ProgressCallback TerminalProgress::callback() {
  return [this](Phase phase, double fraction) {
    throw_if_interrupted();
    if (!quiet_) update(phase, fraction);
  };
}

void TerminalProgress::update(Phase phase, double fraction) {
  const auto now = std::chrono::steady_clock::now();
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  if (fraction <= 0.0) {
    start_ = now;
    last_percent_ = -1;
  }
  if (fraction >= 1.0) {
    const double s = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "%s%-24s done  %8.2f s\n", tty_ ? "\r" : "", phase_name(phase), s);
  } else if (tty_ && percent != last_percent_) {
    std::fprintf(stderr, "\r%-24s %3d %%", phase_name(phase), percent);
  }
  last_percent_ = percent;
  std::fflush(stderr);
}

void TerminalProgress::note(const std::string& line) const {
  if (!quiet_) std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace powercrust::app
