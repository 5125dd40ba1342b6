// SPDX-License-Identifier: GPL-3.0-or-later
// powercrust_compare: per input, in one run, the original power crust
// program (optional), CGAL's advancing-front reconstruction, the powercrust
// app on one and on two threads (text in, binary PLY out), and CGAL's
// Delaunay triangulation of the points alone: times, peak memory, ratios.
// Every run is its own child process; the minimum over --repeat runs is
// kept (other work on the machine only ever adds time).
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "child_process.h"
#include "powercrust/mesh/point_io.h"
#include "reference_runs.h"
#include "shape_samples.h"

namespace powercrust::bench {
namespace {

struct Arguments {
  std::vector<std::string> shapes{"ellipsoid", "torus", "bumpy"};
  std::vector<std::size_t> sizes;
  std::vector<std::string> files;  // point files (PLY or text), e.g. scans
  std::string original;            // path of the original program ("": not run)
  std::size_t original_max = 300000;
  int repeat = 1;
  double limit = 600;  // seconds per run
  std::string work = "/tmp/powercrust_compare";
};

[[noreturn]] void usage(const std::string& problem) {
  std::fprintf(stderr,
               "powercrust_compare: %s\nusage: powercrust_compare [--shapes a,b] [--file PATH]... "
               "[--original PATH] [--original-max N] [--repeat R] [--limit SECONDS] [--work DIR] "
               "[N...]\n",
               problem.c_str());
  std::exit(2);
}

std::size_t count(const std::string& text) {
  char* end = nullptr;
  const unsigned long long n = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || n < 10) usage("not a count >= 10: '" + text + "'");
  return n;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--shapes" && has_value) {
      a.shapes.clear();
      std::stringstream list(argv[++i]);
      for (std::string s; std::getline(list, s, ',');) {
        if (!s.empty() && !is_shape(s)) usage("unknown shape '" + s + "'");
        if (!s.empty()) a.shapes.push_back(s);
      }
    } else if (arg == "--file" && has_value) {
      a.files.push_back(argv[++i]);
    } else if (arg == "--original" && has_value) {
      a.original = argv[++i];
    } else if (arg == "--original-max" && has_value) {
      a.original_max = count(argv[++i]);
    } else if (arg == "--repeat" && has_value) {
      a.repeat = std::max(1, std::atoi(argv[++i]));
    } else if (arg == "--limit" && has_value) {
      a.limit = std::atof(argv[++i]);
    } else if (arg == "--work" && has_value) {
      a.work = argv[++i];
    } else if (!arg.empty() && arg[0] == '-') {
      usage("unknown option '" + arg + "'");
    } else {
      a.sizes.push_back(count(arg));
    }
  }
  if (a.sizes.empty() && a.files.empty()) a.sizes = {20000};
  return a;
}

struct Input {
  std::string name;
  std::string xyz;  // the points as text: what every program reads
  std::size_t points = 0;
};

std::string base_name(const std::string& path) {
  const std::string file = path.substr(path.find_last_of('/') + 1);
  return file.substr(0, file.find_last_of('.'));
}

struct Row {
  Measurement delaunay, original, afr, one, two;
};

Row measure(const Input& in, const Arguments& a) {
  Row row;
  const std::string out = a.work + "/" + in.name;
  row.delaunay = best_of(a.repeat, [&] {
    return run_function([&] { return delaunay_seconds(in.xyz); }, a.limit);
  });
  row.afr = best_of(a.repeat, [&] {
    return run_function([&] { return advancing_front_seconds(in.xyz, out + "_afr.ply"); },
                        a.limit);
  });
  for (unsigned threads : {1u, 2u}) {
    Measurement& m = threads == 1 ? row.one : row.two;
    m = best_of(a.repeat, [&] {
      return run_program({POWERCRUST_APP, in.xyz, "-o", out + "_pc.ply", "-q", "--threads",
                          std::to_string(threads)},
                         a.work, a.limit);
    });
  }
  if (!a.original.empty() && in.points <= a.original_max) {
    const std::string folder = out + "_original";
    mkdir(folder.c_str(), 0755);
    // The original is slow: one run, never repeated.
    row.original = run_program({a.original, "-m", "1000000", "-i", in.xyz}, folder, a.limit);
  }
  return row;
}

std::string cell(const Measurement& m, bool ran) {
  char text[32];
  if (!ran) return "-";
  if (m.timed_out) return ">limit";
  if (!m.ok) return "failed";
  std::snprintf(text, sizeof text, "%.2f", m.seconds);
  return text;
}

std::string ratio(const Measurement& a, const Measurement& b) {
  char text[32];
  if (!a.ok || !b.ok || b.seconds <= 0) return "-";
  std::snprintf(text, sizeof text, "%.2f", a.seconds / b.seconds);
  return text;
}

void print_header() {
  std::printf("%-10s %8s | %7s %8s %8s %8s %8s | %7s %7s %7s %7s | %7s %7s %7s %7s %7s | %6s\n",
              "input", "points", "DT s", "orig s", "AFR s", "pc1 s", "pc2 s", "orig MB", "AFR MB",
              "pc1 MB", "pc2 MB", "pc2/AFR", "orig/p1", "orig/p2", "p2/p1", "p1/DT", "KB/pt");
}

void print_row(const Input& in, const Row& r, bool original_ran) {
  const auto mb = [](const Measurement& m, bool ran) {
    char text[32];
    if (!ran || !m.ok) return std::string("-");
    std::snprintf(text, sizeof text, "%.0f", m.peak_mb);
    return std::string(text);
  };
  char kb[32] = "-";
  if (r.two.ok) std::snprintf(kb, sizeof kb, "%.2f", r.two.peak_mb * 1024.0 / double(in.points));
  std::printf("%-10s %8zu | %7s %8s %8s %8s %8s | %7s %7s %7s %7s | %7s %7s %7s %7s %7s | %6s\n",
              in.name.c_str(), in.points, cell(r.delaunay, true).c_str(),
              cell(r.original, original_ran).c_str(), cell(r.afr, true).c_str(),
              cell(r.one, true).c_str(), cell(r.two, true).c_str(),
              mb(r.original, original_ran).c_str(), mb(r.afr, true).c_str(),
              mb(r.one, true).c_str(), mb(r.two, true).c_str(), ratio(r.two, r.afr).c_str(),
              ratio(r.original, r.one).c_str(), ratio(r.original, r.two).c_str(),
              ratio(r.two, r.one).c_str(), ratio(r.one, r.delaunay).c_str(), kb);
  std::fflush(stdout);
}

std::vector<Input> prepare_inputs(const Arguments& a) {
  std::vector<Input> inputs;
  for (const std::string& shape : a.shapes)
    for (std::size_t n : a.sizes) {
      Input in{shape + "_" + std::to_string(n), "", n};
      in.xyz = a.work + "/" + in.name + ".xyz";
      mesh::write_point_file(sample_shape(shape, n), in.xyz);
      inputs.push_back(in);
    }
  for (const std::string& file : a.files) {
    const auto points = mesh::read_point_file(file).points;
    Input in{base_name(file), a.work + "/" + base_name(file) + ".xyz", points.size()};
    mesh::write_point_file(points, in.xyz);
    inputs.push_back(in);
  }
  return inputs;
}

}  // namespace
}  // namespace powercrust::bench

int main(int argc, char** argv) {
  using namespace powercrust::bench;
  const Arguments args = parse(argc, argv);
  mkdir(args.work.c_str(), 0755);
  const std::vector<Input> inputs = prepare_inputs(args);
  std::printf("pc1/pc2: the powercrust app with --threads 1/2 (text in, binary PLY out); AFR: "
              "CGAL's advancing front; DT: CGAL's Delaunay alone; best of %d run(s), limit %.0f s\n",
              args.repeat, args.limit);
  print_header();
  for (const Input& in : inputs)
    print_row(in, measure(in, args), !args.original.empty() && in.points <= args.original_max);
  return 0;
}
