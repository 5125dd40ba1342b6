// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Progress out of CGAL's point-set processing (the noise handling). With
// oneTBB, CGAL calls its callback from a thread of its own, where an
// exception (a front end's Cancelled) would end the process. This callback
// catches it there, asks CGAL to stop (returns false), and rethrows it in
// the caller's thread once CGAL has returned and joined that thread.
#include <exception>
#include <functional>
#include <mutex>

namespace powercrust::internal {

class StoppableCallback {
 public:
  explicit StoppableCallback(const std::function<void(double)>& fraction) : fraction_(fraction) {}

  // For CGAL::parameters::callback: CGAL's fraction f in [0, 1] is reported
  // as from + (to - from) * f. A lambda, not a std::function: CGAL 5.5 binds
  // a reference to its named parameter's value, which for a std::function
  // is a temporary copy gone before the callback thread runs (a crash); a
  // lambda is converted into a std::function that lives as long as needed.
  auto span(double from, double to) {
    return [this, from, to](double f) {
      if (!fraction_) return true;
      try {
        fraction_(from + (to - from) * f);
        return true;
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!stop_) stop_ = std::current_exception();
        return false;
      }
    };
  }

  // Call after the CGAL function returned (its callback thread is joined).
  bool stopped() const { return static_cast<bool>(stop_); }
  void rethrow_if_stopped() const {
    if (stop_) std::rethrow_exception(stop_);
  }

 private:
  const std::function<void(double)>& fraction_;
  std::mutex mutex_;
  std::exception_ptr stop_;
};

}  // namespace powercrust::internal
