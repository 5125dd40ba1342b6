// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The app is the front end of the scan module: its code (namespace
// scan2solid) names the module's types (powercrust::scan) unqualified.
namespace powercrust::scan {}
namespace scan2solid {
using namespace powercrust::scan;  // NOLINT(google-build-using-namespace)
}  // namespace scan2solid
