// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/scan.h"

#include <filesystem>

#include "powercrust/error.h"

namespace powercrust::scan {
namespace {

Scan read_scan(const std::string& path, const Pose& pose, const PointReader& reader) {
  Scan scan;
  scan.name = std::filesystem::path(path).filename().string();
  ScanPoints read = reader(path);
  scan.points = std::move(read.points);
  scan.normals = std::move(read.normals);
  if (scan.points.empty()) throw powercrust::Error(path + ": no points");
  if (!scan.normals.empty() && scan.normals.size() != scan.points.size())
    throw powercrust::Error(path + ": " + std::to_string(scan.normals.size()) + " normals for " +
                            std::to_string(scan.points.size()) + " points");
  scan.initial_pose = scan.pose = pose;
  return scan;
}

}  // namespace

std::vector<Scan> load_conf_scans(const ConfFile& conf, const PointReader& reader,
                                  const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<Scan> scans;
  for (const ConfScan& entry : conf.scans) {
    scans.push_back(read_scan(entry.path, entry.pose, reader));
    if (progress) progress(scans.size(), conf.scans.size());
  }
  return scans;
}

std::vector<Scan> load_point_files(const std::vector<std::string>& paths, const PointReader& reader,
                                   const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<Scan> scans;
  for (const std::string& path : paths) {
    scans.push_back(read_scan(path, Pose::Identity(), reader));
    if (progress) progress(scans.size(), paths.size());
  }
  return scans;
}

}  // namespace powercrust::scan
