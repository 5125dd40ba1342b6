// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The command-line face of powercrust::Options, shared by both apps so that
// every option has one name, one default and one help text.
#include <CLI/CLI.hpp>

#include "powercrust/options.h"

namespace powercrust::app {

void add_algorithm_options(CLI::App& cli, Options& options);
// After parsing: the defaults that depend on other options (--sharp implies
// the noise test, --noise the outlier removal and smoothing, --delta defaults
// to a quarter of --simplify); then powercrust::validate, which throws
// powercrust::Error for a value out of its range.
void finish_algorithm_options(const CLI::App& cli, Options& options);

}  // namespace powercrust::app
