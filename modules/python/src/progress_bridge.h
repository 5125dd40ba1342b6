// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The library's progress callback, run without the GIL, turned into calls
// of a Python callable and checks for Ctrl-C.
#include <chrono>
#include <exception>
#include <mutex>

#include <pybind11/pybind11.h>

#include "powercrust/progress.h"

namespace powercrust::python {

class ProgressBridge {
 public:
  // callback: None or a callable (phase, fraction); a False return cancels.
  // Construct with the GIL held.
  explicit ProgressBridge(pybind11::object callback);

  // For powercrust::reconstruct. Each call takes the GIL only when a phase
  // starts or ends, or 50 ms after the last time, so that the noise
  // handling's thousands of reports per second cost nothing; then it runs
  // Python's signal handlers (Ctrl-C raises KeyboardInterrupt) and the
  // callable. A Python exception from either, or a False return, is kept
  // and powercrust::Cancelled thrown, which ends the run.
  ProgressCallback callback();

  // After the run threw Cancelled, with the GIL held: rethrows the Python
  // exception that caused it, if any (KeyboardInterrupt, the callable's).
  void rethrow_python_error() const;

 private:
  void report(Phase phase, double fraction);

  pybind11::object callback_;
  std::mutex mutex_;  // CGAL's noise handling reports from its own thread
  std::chrono::steady_clock::time_point last_python_;
  std::exception_ptr python_error_;
};

}  // namespace powercrust::python
