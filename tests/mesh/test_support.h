// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared by the mesh tests: a sampled sphere and its power crust, scratch
// folders, and catching powercrust::Error messages.
#include <functional>
#include <string>
#include <vector>

#include "powercrust/result.h"

namespace powercrust::mesh::test {

// n points uniformly on the unit sphere around the origin, fixed seed.
std::vector<Point> sphere_points(std::size_t n, unsigned seed);

// reconstruct() of 3000 sphere points, computed once per test run.
const Result& sphere_result();

// A fresh empty folder, removed with its contents on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::vector<std::string> entries() const;  // file names, sorted

 private:
  std::string dir_;
};

void write_bytes(const std::string& path, const std::string& bytes);
std::string read_bytes(const std::string& path);

// Runs f and returns the message of the powercrust::Error it throws; a test
// failure if it throws nothing or something else.
std::string error_message(const std::function<void()>& f);

}  // namespace powercrust::mesh::test
