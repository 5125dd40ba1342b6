// SPDX-License-Identifier: GPL-3.0-or-later
#include "pcl_console.h"

#include <pcl/console/print.h>

namespace scan2solid {

void silence_pcl_console() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

}  // namespace scan2solid
