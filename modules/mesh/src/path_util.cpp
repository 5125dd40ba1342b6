// SPDX-License-Identifier: GPL-3.0-or-later
#include "path_util.h"

#include <algorithm>
#include <cctype>

namespace powercrust::mesh::internal {

std::string file_name_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string folder_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

std::string lower_extension(const std::string& path) {
  const std::string name = file_name_of(path);
  const auto dot = name.find_last_of('.');
  // A leading dot marks a hidden file, not an extension.
  if (dot == std::string::npos || dot == 0) return {};
  std::string ext = name.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

}  // namespace powercrust::mesh::internal
