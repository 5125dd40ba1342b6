// SPDX-License-Identifier: GPL-3.0-or-later
// read_point_file: opens the file, picks the reader by extension, and
// applies the checks every format shares.
#include <filesystem>
#include <fstream>
#include <system_error>

#include "path_util.h"
#include "ply_reader.h"
#include "powercrust/error.h"
#include "powercrust/mesh/point_io.h"
#include "read_error.h"
#include "xyz_reader.h"

namespace powercrust::mesh {
namespace {

bool is_text_extension(const std::string& ext) {
  return ext == ".xyz" || ext == ".txt" || ext == ".pts";
}

std::uint64_t size_of(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    internal::fail(path, "cannot open: " + (ec ? ec.message() : "No such file or directory"));
  }
  if (std::filesystem::is_directory(status)) internal::fail(path, "cannot open: is a directory");
  const auto size = std::filesystem::file_size(path, ec);
  // Pipes and devices have no size; the readers then find the end by reading.
  return ec ? UINT64_MAX : static_cast<std::uint64_t>(size);
}

}  // namespace

PointCloudData read_point_file(const std::string& path, const ReadOptions& options) {
  const std::string ext = internal::lower_extension(path);
  if (ext != ".ply" && !is_text_extension(ext)) {
    internal::fail(path, "unknown point file extension '" + ext + "' (supported: .xyz .txt .pts .ply)");
  }
  const std::uint64_t size = size_of(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) internal::fail(path, "cannot open: " + internal::system_reason());

  PointCloudData data = ext == ".ply" ? internal::read_ply(in, size, path, options)
                                      : internal::read_xyz(in, path, options);
  if (data.points.empty()) {
    internal::fail(path, data.skipped_nonfinite == 0
                             ? "no points"
                             : "no points (" + std::to_string(data.skipped_nonfinite) +
                                   " skipped as non-finite)");
  }
  return data;
}

}  // namespace powercrust::mesh
