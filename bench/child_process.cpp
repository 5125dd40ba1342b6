// SPDX-License-Identifier: GPL-3.0-or-later
#include "child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

namespace powercrust::bench {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// Waits for pid, killing it at the limit; fills ok, timed_out, peak_mb.
Measurement wait_for(pid_t pid, double start, double limit_seconds) {
  Measurement m;
  int status = 0;
  rusage usage{};
  while (true) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0) return m;
    if (now() - start > limit_seconds) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      m.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  m.seconds = now() - start;
  m.peak_mb = double(usage.ru_maxrss) / 1024.0;
  m.ok = !m.timed_out && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return m;
}

}  // namespace

Measurement run_program(const std::vector<std::string>& argv, const std::string& folder,
                        double limit_seconds) {
  const double start = now();
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    if (chdir(folder.c_str()) != 0) _exit(127);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    execv(args[0], args.data());
    _exit(127);
  }
  return wait_for(pid, start, limit_seconds);
}

Measurement run_function(const std::function<double()>& f, double limit_seconds) {
  int fd[2];
  if (pipe(fd) != 0) return {};
  const double start = now();
  const pid_t pid = fork();
  if (pid < 0) return {};
  if (pid == 0) {
    close(fd[0]);
    const double seconds = f();
    const bool written = write(fd[1], &seconds, sizeof seconds) == sizeof seconds;
    _exit(written && seconds >= 0 ? 0 : 1);
  }
  close(fd[1]);
  Measurement m = wait_for(pid, start, limit_seconds);
  double seconds = -1;
  if (read(fd[0], &seconds, sizeof seconds) != sizeof seconds) m.ok = false;
  close(fd[0]);
  if (m.ok) m.seconds = seconds;
  return m;
}

Measurement best_of(int repeat, const std::function<Measurement()>& run) {
  Measurement best = run();
  for (int i = 1; i < repeat && best.ok; ++i) {
    const Measurement m = run();
    if (m.ok && m.seconds < best.seconds) best = m;
  }
  return best;
}

}  // namespace powercrust::bench
