// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The page's parts, compiled in from web/ and vendor/three/ (CMake's
// cmake/embed_text.cmake), so that a report needs no file at run time.

namespace powercrust::report::internal {

extern const char kPageTemplate[];  // web/report.html, with @PC_...@ slots
extern const char kPageStyle[];     // web/report.css
extern const char kPageScript[];    // web/report.js, the viewer
extern const char kThreeScript[];   // three.js 0.187.0 + OrbitControls (MIT)

}  // namespace powercrust::report::internal
