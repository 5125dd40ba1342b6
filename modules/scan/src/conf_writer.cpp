// SPDX-License-Identifier: GPL-3.0-or-later
#include <cstdio>

#include "powercrust/error.h"
#include "powercrust/scan/conf_file.h"

namespace powercrust::scan {

std::string conf_line(const std::string& file, const Pose& pose) {
  // R(q) is the transpose of the pose's rotation (see pose_from_conf).
  Eigen::Quaterniond q(Eigen::Matrix3d(pose.linear().transpose()));
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // the same rotation, w >= 0
  const Eigen::Vector3d t = pose.translation();
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, " %.9g %.9g %.9g %.9g %.9g %.9g %.9g", t.x(), t.y(),
                t.z(), q.x(), q.y(), q.z(), q.w());
  return "bmesh " + file + numbers + "\n";
}

std::string conf_text(const std::vector<std::string>& files, const std::vector<Pose>& poses) {
  if (files.size() != poses.size()) throw powercrust::Error("conf_text: one pose per file");
  std::string text = "# poses found by scan2solid (p_world = R(q)^T p + t)\n";
  for (std::size_t i = 0; i < files.size(); ++i) text += conf_line(files[i], poses[i]);
  return text;
}

}  // namespace powercrust::scan
