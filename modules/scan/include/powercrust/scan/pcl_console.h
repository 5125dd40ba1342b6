// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace powercrust::scan {

// PCL prints its warnings (a PLY property it skips, a scan pair with too
// few correspondences) straight to the console. A front end that reports
// errors as one line calls this once to keep PCL quiet.
void silence_pcl_console();

}  // namespace powercrust::scan
