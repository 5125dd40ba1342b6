// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Atomic file replacement: writers write a temporary file next to the
// target and rename it over the target only when it is complete, so an
// interrupted or failed write never leaves a half-written file under the
// target's name.
#include <string>

namespace powercrust::mesh {

class AtomicFile {
 public:
  // Creates an empty temporary file in the target's folder, named
  // ".NAME.tmpPID-N.EXT" so that it keeps the target's extension (OpenMesh
  // picks its writer by extension). Throws powercrust::Error("cannot write
  // TARGET: reason") if the folder is missing or not writable. First removes
  // the temporary files of this target left by processes that no longer
  // exist (killed by SIGKILL, which no handler can catch).
  explicit AtomicFile(std::string target);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& target() const { return target_; }
  const std::string& temp_path() const { return temp_; }

  // Renames the temporary file onto the target. On failure removes the
  // temporary file and throws powercrust::Error("cannot write TARGET: reason").
  void commit();

 private:
  std::string target_;
  std::string temp_;
  int slot_ = -1;  // interrupt-cleanup registration, -1 if none
  bool committed_ = false;
};

// Writes `text` to `path` through an AtomicFile (summaries, .conf files).
// Throws powercrust::Error("cannot write PATH...") on failure.
void write_text_file(const std::string& text, const std::string& path);

// Installs SIGINT and SIGTERM handlers that delete every live AtomicFile's
// temporary file and then exit with status 130. The apps call this once at
// start; calling it again is harmless.
void install_interrupt_cleanup();

}  // namespace powercrust::mesh
