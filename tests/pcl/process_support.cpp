// SPDX-License-Identifier: GPL-3.0-or-later
#include "process_support.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace powercrust::pcl_test {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

ScratchDir::ScratchDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "powercrust_pcl_XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  dir_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  std::filesystem::remove_all(dir_, ignored);
}

std::vector<std::string> CommandResult::lines() const {
  std::vector<std::string> out;
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

CommandResult run_command(const std::string& program, const std::vector<std::string>& arguments) {
  const ScratchDir scratch;
  const std::string log = scratch.path("output.txt");
  std::string command = quoted(program);
  for (const std::string& a : arguments) command += " " + quoted(a);
  command += " > " + quoted(log) + " 2>&1";
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = raw != -1 && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

bool file_exists(const std::string& path) { return std::filesystem::exists(path); }

}  // namespace powercrust::pcl_test
