// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/scan/pcl_console.h"

#include <pcl/console/print.h>

namespace powercrust::scan {

void silence_pcl_console() { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }

}  // namespace powercrust::scan
