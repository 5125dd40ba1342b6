// SPDX-License-Identifier: GPL-3.0-or-later
#include "powercrust/report/snapshot.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "chromium.h"
#include "powercrust/error.h"
#include "powercrust/mesh/atomic_file.h"

namespace powercrust::report {
namespace {

namespace fs = std::filesystem;

bool executable(const fs::path& path) {
  return fs::is_regular_file(path) && access(path.c_str(), X_OK) == 0;
}

std::string in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "/usr/bin:/bin");
  std::string folder;
  while (std::getline(folders, folder, ':'))
    if (!folder.empty() && executable(fs::path(folder) / name)) return (fs::path(folder) / name).string();
  return {};
}

}  // namespace

std::string find_chromium(const SnapshotOptions& options) {
  std::string chosen = options.chromium;
  if (chosen.empty() && std::getenv("POWERCRUST_CHROMIUM")) chosen = std::getenv("POWERCRUST_CHROMIUM");
  if (!chosen.empty()) {
    const std::string found = chosen.find('/') == std::string::npos ? in_path(chosen) : chosen;
    if (found.empty() || !executable(found))
      throw Error("the snapshot needs Chromium: " + chosen + " is not an executable");
    return found;
  }
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    if (std::string found = in_path(name); !found.empty()) return found;
  throw Error("the snapshot needs Chromium, which is not installed (Debian: apt-get install chromium)");
}

void write_snapshot(const Result& result, const mesh::PolyMesh& crust, ReportContent content,
                    const std::string& png_path, const SnapshotOptions& options) {
  const std::string chromium = find_chromium(options);
  content.snapshot = true;
  content.snapshot_width = options.width;
  content.snapshot_height = options.height;
  // Half the window cannot show more detail than this, and the samples are
  // not drawn: a smaller page loads faster.
  content.budget.crust_triangles = std::min<std::size_t>(content.budget.crust_triangles, 120000);
  content.budget.axis_triangles = std::min<std::size_t>(content.budget.axis_triangles, 100000);
  content.budget.samples = 0;
  mesh::AtomicFile png(png_path);
  // The page beside the PNG's temporary file, removed in any case.
  struct RemovedAtExit {
    std::string path;
    ~RemovedAtExit() {
      std::error_code ignored;
      fs::remove(path, ignored);
    }
  } page{png.temp_path() + ".html"};
  write_html_report(result, crust, content, page.path);
  try {
    internal::chromium_screenshot(chromium, fs::absolute(page.path).string(),
                                  fs::absolute(png.temp_path()).string(), options.width,
                                  options.height, options.timeout_seconds);
  } catch (const Error& e) {
    throw Error("cannot write " + png_path + ": " + e.what());
  }
  png.commit();
}

}  // namespace powercrust::report
