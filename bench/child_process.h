// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One measured run in a child process, so that its peak memory is its own
// (getrusage of the waited-for child) and a run past the time limit can be
// stopped.
#include <functional>
#include <string>
#include <vector>

namespace powercrust::bench {

struct Measurement {
  bool ok = false;         // exited with status 0 within the limit
  bool timed_out = false;  // killed at the limit
  double seconds = 0;      // wall clock, or what the child reported
  double peak_mb = 0;      // maximum resident set size
};

// Runs argv (argv[0] a path) in `folder`, stdout and stderr to /dev/null.
Measurement run_program(const std::vector<std::string>& argv, const std::string& folder,
                        double limit_seconds);

// Runs f in a forked child; f returns the seconds to report (the part of its
// work being timed), or a negative number for a failure.
Measurement run_function(const std::function<double()>& f, double limit_seconds);

// The minimum time over `repeat` runs (peak memory: of the fastest).
Measurement best_of(int repeat, const std::function<Measurement()>& run);

}  // namespace powercrust::bench
