// SPDX-License-Identifier: GPL-3.0-or-later
#include "app_main.h"

#include <cstdio>
#include <new>

#include "interrupt.h"
#include "powercrust/error.h"

namespace powercrust::app {

// Returns -1 when the app should go on, else its exit code.
int parse_arguments(CLI::App& cli, int argc, char** argv, const char* name) {
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", name, e.what());
    return 1;
  }
  return -1;
}

int run_guarded(const char* name, const std::function<int()>& work) {
  install_interrupt_handling();
  try {
    return work();
  } catch (const Cancelled&) {  // Ctrl-C while the library ran (interrupt.h)
    std::fprintf(stderr, "%s: interrupted\n", name);
    return 130;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", name);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
  }
  return 1;
}

}  // namespace powercrust::app
