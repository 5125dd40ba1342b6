// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cctype>
#include <cmath>
#include <charconv>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "powercrust/error.h"
#include "powercrust/scan/scan.h"

namespace powercrust::scan {
namespace {

bool parse_number(const std::string& word, double& value) {
  const char* end = word.data() + word.size();
  auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end && std::isfinite(value);
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

std::vector<Point> read_xyz_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw powercrust::Error(path + ": no such file");
  std::vector<Point> points;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string w[3];
    if (!(words >> w[0])) continue;  // blank or comment
    Point p;
    bool ok = bool(words >> w[1] >> w[2]);
    for (int k = 0; ok && k < 3; ++k) ok = parse_number(w[k], p[k]);
    if (!ok)
      throw powercrust::Error(path + ":" + std::to_string(number) +
                              ": expected three finite numbers x y z");
    points.push_back(p);
  }
  if (points.empty()) throw powercrust::Error(path + ": no points");
  return points;
}

std::vector<Point> read_scan_points(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".ply") return read_ply_points(path);
  if (ext == ".pcd") return read_pcd_points(path);
  if (ext == ".xyz" || ext == ".txt" || ext == ".pts") return read_xyz_points(path);
  throw powercrust::Error(path + ": unknown scan format (use .ply, .pcd or .xyz)");
}

}  // namespace powercrust::scan
