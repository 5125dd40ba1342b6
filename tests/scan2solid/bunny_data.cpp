// SPDX-License-Identifier: GPL-3.0-or-later
#include "bunny_data.h"

#include <stdexcept>

#include "powercrust/scan/conf_file.h"

namespace powercrust::scan::test {

std::string bunny_conf_path() {
  return std::string(POWERCRUST_SOURCE_DIR) + "/datasets/stanford_bunny/data/bun.conf";
}

std::vector<Scan> load_bunny_scans(const std::vector<std::string>& files) {
  const ConfFile all = read_conf_file(bunny_conf_path());
  ConfFile wanted;
  for (const std::string& file : files) {
    bool found = false;
    for (const ConfScan& scan : all.scans)
      if (scan.file == file) wanted.scans.push_back(scan), found = true;
    if (!found) throw std::runtime_error(file + " is not in bun.conf");
  }
  return load_conf_scans(wanted, read_ply_points);
}

}  // namespace powercrust::scan::test
