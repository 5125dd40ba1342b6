// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_support.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "powercrust/error.h"
#include "powercrust/reconstruct.h"

namespace powercrust::mesh::test {

std::vector<Point> sphere_points(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> z_of(-1.0, 1.0), angle_of(0.0, 2.0 * M_PI);
  std::vector<Point> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Uniform z and angle give a uniform density on the sphere (Archimedes).
    const double z = z_of(rng), a = angle_of(rng), r = std::sqrt(1.0 - z * z);
    points.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return points;
}

const Result& sphere_result() {
  static const Result result = reconstruct(sphere_points(3000, 20240611));
  return result;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  const auto base = std::filesystem::temp_directory_path();
  dir_ = (base / ("powercrust_mesh_test_" + std::to_string(::getpid()) + "_" +
                  std::to_string(++counter)))
             .string();
  std::filesystem::remove_all(dir_);
  std::filesystem::create_directories(dir_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

std::vector<std::string> TempDir::entries() const {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir_)) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string error_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected powercrust::Error, got another exception: " << e.what();
    return {};
  }
  ADD_FAILURE() << "expected powercrust::Error, nothing was thrown";
  return {};
}

}  // namespace powercrust::mesh::test
