// SPDX-License-Identifier: GPL-3.0-or-later
#include "scan_progress.h"

#include <unistd.h>

#include <cstdio>

namespace scan2solid::app {

ScanProgress::ScanProgress(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr))) {}

StageProgress ScanProgress::callback() {
  if (quiet_) return {};
  return [this](Stage stage, std::size_t done, std::size_t total) { update(stage, done, total); };
}

void ScanProgress::update(Stage stage, std::size_t done, std::size_t total) {
  const auto now = std::chrono::steady_clock::now();
  if (int(stage) != stage_) stage_ = int(stage), start_ = now;  // a stage starts
  const int percent = total ? int(100.0 * double(done) / double(total) + 0.5) : 100;
  if (done >= total) {
    const double s = std::chrono::duration<double>(now - start_).count();
    std::fprintf(stderr, "%s%-24s %4zu/%-4zu done %8.2f s\n", tty_ ? "\r" : "", stage_name(stage),
                 done, total, s);
    stage_ = -1;  // a later report of the same stage starts it again
  } else if (tty_) {
    std::fprintf(stderr, "\r%-24s %4zu/%-4zu %3d %%", stage_name(stage), done, total, percent);
  }
  std::fflush(stderr);
}

}  // namespace scan2solid::app
