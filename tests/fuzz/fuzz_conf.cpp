// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer harness: scan2solid's Stanford .conf parser on arbitrary bytes.
// Every scan it accepts has a file name and a finite rigid pose.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "powercrust/scan/conf_file.h"
#include "powercrust/error.h"
#include "reader_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const powercrust::scan::ConfFile conf = powercrust::scan::parse_conf(in, "fuzz.conf", "scans");
    if (conf.scans.empty()) powercrust::fuzz::broken("conf accepted without scans");
    for (const powercrust::scan::ConfScan& s : conf.scans) {
      if (s.file.empty() || s.line < 1) powercrust::fuzz::broken("scan without file or line");
      if (!s.pose.matrix().allFinite()) powercrust::fuzz::broken("non-finite pose");
      const double det = s.pose.linear().determinant();
      if (!(std::abs(det - 1) < 1e-6)) powercrust::fuzz::broken("pose is not a rotation");
    }
    for (const std::string& note : conf.notes) powercrust::fuzz::check_message(note);
  } catch (const powercrust::Error& e) {
    powercrust::fuzz::check_message(e.what());
  }
  return 0;
}
