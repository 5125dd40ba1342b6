// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <istream>
#include <string>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// One `bmesh FILE tx ty tz qx qy qz qw` line of a Stanford .conf file.
struct ConfScan {
  std::string file;  // as written in the conf
  std::string path;  // resolved against the conf's folder
  Pose pose;         // scan frame -> world (see pose_from_conf)
  int line = 0;      // 1-based line number, for messages
};

struct ConfFile {
  std::vector<ConfScan> scans;
  // Lines that were neither bmesh, camera, blank nor '#' comments, e.g.
  // "bun.conf:12: ignored 'mesh' line". camera lines (the viewer) are skipped.
  std::vector<std::string> notes;
};

// Parses conf text. `name` prefixes messages ("bun.conf:3: ..."), `folder`
// is where relative scan files are looked up. Throws powercrust::Error on a
// malformed bmesh line. Does not touch the scan files.
ConfFile parse_conf(std::istream& in, const std::string& name, const std::string& folder);

// Reads a .conf file and checks that every scan file it names exists; throws
// powercrust::Error naming the conf line of the first missing scan.
ConfFile read_conf_file(const std::string& path);

}  // namespace powercrust::scan

namespace powercrust::scan {

// The inverse of pose_from_conf: `bmesh FILE tx ty tz qx qy qz qw` (w last,
// p_world = R(q)^T p + t), 9 significant digits, w >= 0.
std::string conf_line(const std::string& file, const Pose& pose);

// A whole .conf: one bmesh line per scan, after a comment naming the tool.
// Reading it back with parse_conf gives the poses again (to 1e-9).
std::string conf_text(const std::vector<std::string>& files, const std::vector<Pose>& poses);

}  // namespace powercrust::scan
