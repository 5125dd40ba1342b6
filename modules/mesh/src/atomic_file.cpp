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

extern "C" void on_interrupt(int) {
  internal::remove_registered_temps();
  ::_exit(130);
}

}  // namespace

AtomicFile::AtomicFile(std::string target) : target_(std::move(target)) {
  if (internal::file_name_of(target_).empty()) cannot_write(target_, "no file name");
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

void install_interrupt_cleanup() {
  struct sigaction action;
  std::memset(&action, 0, sizeof action);
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

}  // namespace powercrust::mesh
