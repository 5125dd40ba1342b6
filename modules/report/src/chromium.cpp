// SPDX-License-Identifier: GPL-3.0-or-later
#include "chromium.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "powercrust/error.h"

namespace powercrust::report::internal {
namespace {

namespace fs = std::filesystem;

// A fresh profile folder, removed when done: Chromium refuses to share one.
struct TempFolder {
  fs::path path;
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "powercrust-chromium-XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw Error("cannot create a temporary folder for Chromium");
    path = pattern;
  }
  ~TempFolder() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};

std::vector<std::string> arguments(const std::string& chromium, const std::string& html,
                                   const std::string& png, int width, int height,
                                   const fs::path& profile) {
  return {chromium, "--headless", "--no-sandbox", "--disable-gpu", "--use-gl=angle",
          "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--hide-scrollbars",
          "--disable-background-networking", "--disable-component-update", "--disable-sync",
          "--no-first-run", "--no-default-browser-check", "--mute-audio",
          "--user-data-dir=" + profile.string(), "--screenshot=" + png,
          "--window-size=" + std::to_string(width) + "," + std::to_string(height),
          "file://" + html};
}

// The last line Chromium wrote that says ERROR, for the message.
std::string last_error(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find("ERROR") != std::string::npos) last = line;
  return last.empty() ? "no message" : last;
}

pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw Error("cannot start " + args[0]);
  if (pid == 0) {
    const int out = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (out >= 0) dup2(out, 1), dup2(out, 2);
    // Same process group as the app: Ctrl-C on the terminal stops the
    // browser too, rather than leaving it to write into a removed file.
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for the child; false if it ran over the timeout (it is then killed).
bool wait_for(pid_t pid, double timeout_seconds, int& status) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration<double>(timeout_seconds);
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);  // its helper processes exit with it
      waitpid(pid, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

}  // namespace

void chromium_screenshot(const std::string& chromium, const std::string& html,
                         const std::string& png, int width, int height, double timeout_seconds) {
  TempFolder profile;
  const fs::path log = profile.path / "chromium.log";
  const pid_t pid = spawn(arguments(chromium, html, png, width, height, profile.path / "profile"), log);
  int status = 0;
  if (!wait_for(pid, timeout_seconds, status))
    throw Error("Chromium did not finish within " + std::to_string(int(timeout_seconds)) + " s");
  std::error_code error;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || fs::file_size(png, error) == 0 || error)
    throw Error("Chromium failed (" + last_error(log) + ")");
}

}  // namespace powercrust::report::internal
