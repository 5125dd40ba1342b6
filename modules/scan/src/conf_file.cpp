// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/conf_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "powercrust/error.h"

namespace powercrust::scan {
namespace {

namespace fs = std::filesystem;

// conf files round quaternions to about 6 digits; a length further from 1
// is not a rotation (e.g. a zero quaternion, or columns in the wrong order).
constexpr double kQuaternionTolerance = 1e-3;

// from_chars, unlike strtod/stream extraction, ignores the C locale.
bool parse_number(const std::string& word, double& value) {
  const char* end = word.data() + word.size();
  auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end;
}

std::vector<std::string> split(const std::string& line) {
  std::istringstream words(line);
  std::vector<std::string> out;
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}

ConfScan parse_bmesh(const std::vector<std::string>& words, const std::string& where,
                     const fs::path& folder) {
  double v[7];
  bool ok = words.size() == 9;
  for (int i = 0; ok && i < 7; ++i) ok = parse_number(words[i + 2], v[i]);
  if (!ok) throw powercrust::Error(where + "bmesh needs a file and 7 numbers");
  // from_chars reads "nan" and "inf", and a zero quaternion would silently
  // become the identity: both are broken poses (found by tests/fuzz).
  for (int i = 0; i < 7; ++i) {
    if (!std::isfinite(v[i])) throw powercrust::Error(where + "bmesh has a non-finite number");
  }
  const double length = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5] + v[6] * v[6]);
  if (!(std::abs(length - 1) <= kQuaternionTolerance)) {
    throw powercrust::Error(where + "bmesh quaternion has length " + std::to_string(length) +
                            ", not 1");
  }
  ConfScan scan;
  scan.file = words[1];
  scan.path = (folder / words[1]).lexically_normal().string();
  scan.pose = pose_from_conf({v[0], v[1], v[2]}, v[3], v[4], v[5], v[6]);
  return scan;
}

}  // namespace

ConfFile parse_conf(std::istream& in, const std::string& name, const std::string& folder) {
  ConfFile conf;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::vector<std::string> words = split(line);
    if (words.empty() || words[0][0] == '#' || words[0] == "camera") continue;
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (words[0] == "bmesh") {
      conf.scans.push_back(parse_bmesh(words, where, folder));
      conf.scans.back().line = number;
    } else {
      conf.notes.push_back(where + "ignored '" + words[0] + "' line");
    }
  }
  if (conf.scans.empty()) throw powercrust::Error(name + ": no bmesh lines");
  return conf;
}

ConfFile read_conf_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw powercrust::Error("cannot open conf file " + path);
  const fs::path p(path);
  const std::string name = p.filename().string();
  ConfFile conf = parse_conf(in, name, p.parent_path().string());
  for (const ConfScan& scan : conf.scans) {
    if (!fs::is_regular_file(scan.path))
      throw powercrust::Error(name + ":" + std::to_string(scan.line) + ": scan file '" + scan.file +
                              "' not found (" + scan.path + ")");
  }
  return conf;
}

}  // namespace powercrust::scan
