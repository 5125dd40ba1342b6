// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shows the library's progress on a terminal: one line per phase with its
// percentage, redrawn in place on a TTY, and its time when it ends.
#include <chrono>
#include <string>

#include "powercrust/progress.h"

namespace powercrust::app {

class TerminalProgress {
 public:
  explicit TerminalProgress(bool quiet);
  ProgressCallback callback();
  // A line of its own (e.g. a summary), unless quiet.
  void note(const std::string& line) const;
  bool quiet() const { return quiet_; }

 private:
  void update(Phase phase, double fraction);
  bool quiet_;
  bool tty_;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace powercrust::app
