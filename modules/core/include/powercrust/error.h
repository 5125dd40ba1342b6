// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <stdexcept>
#include <string>

namespace powercrust {

// Every failure the library reports: bad input or options. The message is
// one line, meant to be shown to the user as it is.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// The run was asked to stop: a progress callback threw it. The library
// reports progress often enough (at least every 0.5 s of work) that a
// front end's Ctrl-C ends a run promptly; nothing is leaked, no result is
// returned.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

}  // namespace powercrust
