// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/mesh/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "path_util.h"
#include "powercrust/error.h"
#include "temp_registry.h"

namespace powercrust::mesh {
namespace {

std::atomic<unsigned> g_counter{0};

[[noreturn]] void cannot_write(const std::string& target, const std::string& reason) {
  throw Error("cannot write " + target + ": " + reason);
}

// ".NAME.tmpPID-N.EXT" next to the target; N makes names unique within the
// process, the pid across processes.
std::string temp_name(const std::string& target) {
  return internal::folder_of(target) + "." + internal::file_name_of(target) + ".tmp" +
         std::to_string(::getpid()) + "-" + std::to_string(++g_counter) +
         internal::lower_extension(target);
}

// A process killed by a signal it cannot catch (SIGKILL, the OOM killer)
// leaves its temporary file. Writing the same target again removes such
// ".NAME.tmpPID-N.EXT" files of processes that no longer exist; a live
// process's (or a reused pid's) file is left alone.
bool is_digits(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

void remove_stale_temps(const std::string& target) {
  const std::string prefix = "." + internal::file_name_of(target) + ".tmp";
  const std::string ext = internal::lower_extension(target);
  const std::string folder = internal::folder_of(target);
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder.empty() ? "." : folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name.size() < prefix.size() + ext.size() ||
        name.compare(name.size() - ext.size(), ext.size(), ext) != 0)
      continue;
    const std::string middle = name.substr(prefix.size(), name.size() - prefix.size() - ext.size());
    const auto dash = middle.find('-');
    if (dash == std::string::npos || !is_digits(middle.substr(0, dash)) ||
        !is_digits(middle.substr(dash + 1)) || dash > 9)
      continue;
    const pid_t pid = static_cast<pid_t>(std::stol(middle.substr(0, dash)));
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::filesystem::remove(entry.path(), ec);
  }
}

extern "C" void on_interrupt(int) {
  internal::remove_registered_temps();
  ::_exit(130);
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (internal::file_name_of(target_).empty()) cannot_write(target_, "no file name");
  remove_stale_temps(target_);
  // Creating the file now (exclusively) claims the name and finds a missing
  // or read-only folder before any work is done.
  for (int attempt = 0;; ++attempt) {
    temp_ = temp_name(target_);
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      break;
    }
    if (errno != EEXIST || attempt == 100) cannot_write(target_, std::strerror(errno));
  }
  // Absolute, so that the interrupt handler finds it after a chdir.
  std::error_code ec;
  const auto absolute = std::filesystem::absolute(temp_, ec);
  slot_ = internal::register_temp(ec ? temp_ : absolute.string());
}

AtomicFile::~AtomicFile() {
  if (!committed_) std::remove(temp_.c_str());
  internal::unregister_temp(slot_);
}

void AtomicFile::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_.c_str());
    committed_ = true;  // nothing left to remove
    cannot_write(target_, reason);
  }
  committed_ = true;
  internal::unregister_temp(slot_);
  slot_ = -1;
}

void write_text_file(const std::string& text, const std::string& path) {
  AtomicFile file(path);
  std::ofstream out(file.temp_path(), std::ios::binary);
  out << text;
  out.close();
  if (!out) cannot_write(path, "write failed");
  file.commit();
}

void install_interrupt_cleanup() {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace powercrust::mesh
