// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Running headless Chromium as a child process to photograph a page.
#include <string>

namespace powercrust::report::internal {

// Takes a screenshot of file `html` (an absolute path) into `png`, the
// window width x height, WebGL on SwiftShader. Throws powercrust::Error
// with the browser's last message line if it fails or exceeds the timeout.
void chromium_screenshot(const std::string& chromium, const std::string& html,
                         const std::string& png, int width, int height, double timeout_seconds);

}  // namespace powercrust::report::internal
