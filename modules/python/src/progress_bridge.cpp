// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress_bridge.h"

#include "powercrust/error.h"

namespace py = pybind11;

namespace powercrust::python {
namespace {

// Often enough that Ctrl-C feels immediate, rarely enough that taking the
// GIL is free.
constexpr std::chrono::milliseconds kPythonInterval{50};

}  // namespace

ProgressBridge::ProgressBridge(py::object callback)
    : callback_(std::move(callback)), last_python_(std::chrono::steady_clock::now()) {
  if (!callback_.is_none() && !PyCallable_Check(callback_.ptr()))
    throw Error("progress must be a callable (phase, fraction), or None");
}

ProgressCallback ProgressBridge::callback() {
  return [this](Phase phase, double fraction) { report(phase, fraction); };
}

void ProgressBridge::report(Phase phase, double fraction) {
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  const bool boundary = fraction <= 0.0 || fraction >= 1.0;
  if (!boundary && now - last_python_ < kPythonInterval) return;
  last_python_ = now;
  py::gil_scoped_acquire gil;
  try {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (callback_.is_none()) return;
    const py::object answer = callback_(phase, fraction);
    if (answer.is(py::bool_(false))) throw Cancelled();
  } catch (const py::error_already_set&) {
    python_error_ = std::current_exception();
    throw Cancelled();
  }
}

void ProgressBridge::rethrow_python_error() const {
  if (python_error_) std::rethrow_exception(python_error_);
}

}  // namespace powercrust::python
