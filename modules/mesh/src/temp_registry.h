// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The live temporary files, kept where a signal handler can reach them
// without allocating or locking.
#include <string>

namespace powercrust::mesh::internal {

// Returns a slot number for unregister_temp, or -1 if the path could not be
// registered (too long, or too many live files): the file is then simply
// not cleaned up on interrupt.
int register_temp(const std::string& path);
void unregister_temp(int slot);

// Async-signal-safe: unlinks every registered file.
void remove_registered_temps();

}  // namespace powercrust::mesh::internal
