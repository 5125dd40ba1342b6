// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The Stanford bunny scans shipped in datasets/stanford_bunny, for tests.
#include <string>
#include <vector>

#include "powercrust/scan/scan.h"

namespace powercrust::scan::test {

std::string bunny_conf_path();

// The scans of bun.conf with these file names (e.g. "bun000.ply"), read and
// placed at their conf poses, in the order asked for.
std::vector<Scan> load_bunny_scans(const std::vector<std::string>& files);

}  // namespace powercrust::scan::test
