// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// For tests that run the programs as processes: a scratch folder and a
// command runner that keeps what the program printed.
#include <string>
#include <vector>

namespace powercrust::pcl_test {

// A fresh empty folder under the system's temporary folder, removed with
// its contents on destruction.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

 private:
  std::string dir_;
};

struct CommandResult {
  int status = -1;       // exit status, -1 if it did not exit normally
  std::string output;    // stdout and stderr together
  std::vector<std::string> lines() const;
};

// Runs program with arguments (each quoted for the shell).
CommandResult run_command(const std::string& program, const std::vector<std::string>& arguments);

bool file_exists(const std::string& path);

}  // namespace powercrust::pcl_test
