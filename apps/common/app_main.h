// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What every command-line app does around its work: parse the options
// (a parse error is one line and exit 1, --help prints and exits 0), clean
// up temporary outputs on Ctrl-C (or cancel the library's run, interrupt.h:
// "NAME: interrupted", exit 130), and turn any failure into one line on
// stderr and exit code 1.
#include <functional>

#include <CLI/CLI.hpp>

namespace powercrust::app {

int parse_arguments(CLI::App& cli, int argc, char** argv, const char* name);
int run_guarded(const char* name, const std::function<int()>& work);

}  // namespace powercrust::app
