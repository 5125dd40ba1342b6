// SPDX-License-Identifier: GPL-3.0-or-later
// Writes a Stanford-style multi-scan set of an object scan2solid has never
// seen: 15 range images of a torus (R 60 mm, r 25 mm, in metres like the
// Stanford scans), each an ASCII PLY with a range_grid in its own scanner
// frame, and a .conf with a camera line, a mesh line (to be ignored) and
// one bmesh pose per scan in the Stanford convention p_world = R(q)^T p + t.
// usage: virtual_scans OUTDIR          writes the set
//        virtual_scans --check OFF     prints the largest and mean distance
//                                      of the mesh's vertices to the torus
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMajor = 0.06, kMinor = 0.025;  // torus around the y axis (Stanford's up)
constexpr int kGrid = 110;                       // range image columns and rows
constexpr double kHalfWidth = 0.095;             // of the orthographic view, metres
constexpr double kNoise = 0.0001;                // 0.1 mm, a Cyberware scanner's order

double torus_distance(const Eigen::Vector3d& p) {
  const double ring = std::hypot(p.x(), p.z()) - kMajor;
  return std::hypot(ring, p.y()) - kMinor;
}

// First hit of the ray from o along unit d, by sphere tracing the exact
// distance function; false when it misses.
bool first_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Eigen::Vector3d& hit) {
  double t = 0;
  for (int i = 0; i < 400 && t < 1.0; ++i) {
    const double s = torus_distance(o + t * d);
    if (s < 1e-9) {
      hit = o + t * d;
      return true;
    }
    t += s;
  }
  return false;
}

struct Scan {
  Eigen::Quaterniond q;  // scanner frame -> world: p_world = R(q)^T p + t
  Eigen::Vector3d t;
};

// Views all around at three elevations, as a turntable with a tilting head
// would take them; a pose error of a few mm and degrees is for ICP to fix
// only in the poses written, not here: these are the true poses.
Scan view(int i, std::mt19937& rng) {
  const double azimuth = 2 * kPi * i / 15.0;
  const double elevation = (i % 3 - 1) * 40.0 * kPi / 180.0;
  const Eigen::Matrix3d to_world =
      (Eigen::AngleAxisd(azimuth, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(elevation, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  std::uniform_real_distribution<double> shift(-0.01, 0.01);
  Scan s;
  s.q = Eigen::Quaterniond(to_world.transpose());  // R(q)^T = to_world
  s.t = Eigen::Vector3d(shift(rng), shift(rng), shift(rng));
  return s;
}

// The scanner looks along -z of its frame; its origin sits at world point t.
std::vector<Eigen::Vector3d> range_image(const Scan& s, std::mt19937& rng,
                                         std::vector<int>& grid) {
  const Eigen::Matrix3d to_world = s.q.toRotationMatrix().transpose();
  std::normal_distribution<double> noise(0, kNoise);
  std::vector<Eigen::Vector3d> points;
  grid.assign(kGrid * kGrid, -1);
  for (int row = 0; row < kGrid; ++row)
    for (int col = 0; col < kGrid; ++col) {
      const Eigen::Vector3d local(kHalfWidth * (2.0 * col / (kGrid - 1) - 1),
                                  kHalfWidth * (1 - 2.0 * row / (kGrid - 1)), 0.5);
      Eigen::Vector3d hit;
      if (!first_hit(to_world * local + s.t, to_world * Eigen::Vector3d(0, 0, -1), hit)) continue;
      grid[row * kGrid + col] = int(points.size());
      const Eigen::Vector3d in_scanner = to_world.transpose() * (hit - s.t);
      points.push_back(in_scanner + Eigen::Vector3d(0, 0, noise(rng)));
    }
  return points;
}

bool write_scan(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                const std::vector<int>& grid) {
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nobj_info is_cyberware_data 1\nobj_info num_cols " << kGrid
      << "\nobj_info num_rows " << kGrid << "\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement range_grid "
      << grid.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  char line[96];
  for (const Eigen::Vector3d& p : points) {
    std::snprintf(line, sizeof line, "%.7f %.7f %.7f\n", p.x(), p.y(), p.z());
    out << line;
  }
  for (int index : grid) out << (index < 0 ? "0\n" : "1 " + std::to_string(index) + "\n");
  return bool(out);
}

// Reads the vertices of an OFF file (as scan2solid writes it).
int check(const char* path) {
  std::ifstream in(path);
  std::string magic;
  std::size_t vertices = 0, faces = 0, edges = 0;
  if (!(in >> magic >> vertices >> faces >> edges) || magic != "OFF" || vertices == 0) {
    std::fprintf(stderr, "virtual_scans: cannot read %s\n", path);
    return 1;
  }
  double largest = 0, sum = 0;
  for (std::size_t i = 0; i < vertices; ++i) {
    Eigen::Vector3d p;
    if (!(in >> p.x() >> p.y() >> p.z())) return 1;
    const double d = std::abs(torus_distance(p));
    largest = std::max(largest, d);
    sum += d;
  }
  std::printf("%.9g %.9g\n", largest, sum / double(vertices));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--check") return check(argv[2]);
  if (argc != 2) {
    std::fprintf(stderr, "usage: virtual_scans OUTDIR | --check OFF\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::mt19937 rng(2001);
  std::ofstream conf(dir + "/torus.conf");
  conf << "camera 0.0 0.0 0.5 0.0 0.0 0.0 1.0\nmesh torus_zipper.ply 0 0 0 0 0 0 1\n";
  for (int i = 0; i < 15; ++i) {
    const Scan s = view(i, rng);
    std::vector<int> grid;
    const auto points = range_image(s, rng, grid);
    const std::string name = "torus_" + std::to_string(i * 24) + ".ply";
    if (!write_scan(dir + "/" + name, points, grid)) return 1;
    char line[256];
    std::snprintf(line, sizeof line, "bmesh %s %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", name.c_str(),
                  s.t.x(), s.t.y(), s.t.z(), s.q.x(), s.q.y(), s.q.z(), s.q.w());
    conf << line;
  }
  return conf ? 0 : 1;
}
