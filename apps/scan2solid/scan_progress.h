// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scan stages' progress on a terminal, in the style of the power crust
// phases (apps/common/terminal_progress.h): one line per stage with its
// count and percentage, redrawn in place on a TTY, and its time at the end.
#include <chrono>

#include "powercrust/scan/stage.h"
#include "scan_namespace.h"

namespace scan2solid::app {

class ScanProgress {
 public:
  explicit ScanProgress(bool quiet);
  StageProgress callback();

 private:
  void update(Stage stage, std::size_t done, std::size_t total);
  bool quiet_;
  bool tty_;
  int stage_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace scan2solid::app
