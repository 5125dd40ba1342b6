// SPDX-License-Identifier: GPL-3.0-or-later
// registration_compare: the scan module's two point-to-plane ICP codes
// (IcpMethod::Own, icp.cpp, and IcpMethod::Pcl, PCL's
// IterativeClosestPointWithNormals with its rejectors, pcl_icp.cpp) and its
// two global steps (GlobalMethod::Rounds and Joint, joint_alignment.cpp)
// side by side, in one run, on the same filtered scans from a Stanford .conf.
// Per variant: the registration's time (trees, overlaps, pairwise ICP,
// global step, residuals), the median point-to-plane residual per scan after
// it, and how far it moved the scans from the conf; then how far apart the
// two ICP codes put each scan.
#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "powercrust/error.h"
#include "powercrust/scan/conf_file.h"
#include "powercrust/scan/outlier_filter.h"
#include "powercrust/scan/pose_difference.h"
#include "powercrust/scan/registration.h"
#include "powercrust/scan/scan.h"

namespace {

namespace ps = powercrust::scan;

struct Outcome {
  double seconds = 0;
  std::vector<double> residuals;  // per scan, after
  std::vector<double> before;     // per scan, at the conf poses
  std::vector<ps::Pose> poses;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double registration_seconds(const ps::RegistrationReport& r) {
  double total = 0;
  for (double s : r.stage_seconds) total += s;
  return total;
}

Outcome run(std::vector<ps::Scan> scans, ps::IcpMethod method,
            ps::GlobalMethod global = ps::GlobalMethod::Rounds) {
  ps::RegistrationOptions options;
  options.icp_method = method;
  options.global = global;
  const ps::RegistrationReport r = ps::register_scans(scans, options);
  Outcome out;
  out.seconds = registration_seconds(r);
  for (const auto& a : r.scans) out.residuals.push_back(a.residual_after);
  for (const auto& a : r.scans) out.before.push_back(a.residual_before);
  for (const auto& s : scans) out.poses.push_back(s.pose);
  return out;
}

std::vector<ps::Scan> filtered_scans(const std::string& conf) {
  std::vector<ps::Scan> scans = ps::load_conf_scans(ps::read_conf_file(conf), ps::read_scan_points);
  for (ps::Scan& s : scans) s.points = ps::remove_outliers(s.points, {});
  return scans;
}

double mean(const std::vector<double>& v) {
  double sum = 0;
  for (double x : v) sum += x;
  return v.empty() ? 0 : sum / double(v.size());
}

// The largest sample offset and turn between two pose sets, over all scans.
std::pair<double, double> largest_difference(const std::vector<ps::Scan>& scans,
                                             const std::vector<ps::Pose>& a,
                                             const std::vector<ps::Pose>& b) {
  double turn = 0, offset = 0;
  for (std::size_t s = 0; s < scans.size(); ++s) {
    turn = std::max(turn, ps::rotation_degrees(a[s], b[s]));
    offset = std::max(offset, ps::largest_offset(a[s], b[s], scans[s].points));
  }
  return {offset, turn};
}

void compare(const std::string& conf, int repeat) {
  const std::vector<ps::Scan> scans = filtered_scans(conf);
  std::vector<ps::Pose> given;
  for (const ps::Scan& s : scans) given.push_back(s.pose);
  std::vector<Outcome> own, pcl, joint;
  for (int r = 0; r < repeat; ++r) {  // alternate, so load drifts hit all
    own.push_back(run(scans, ps::IcpMethod::Own));
    pcl.push_back(run(scans, ps::IcpMethod::Pcl));
    joint.push_back(run(scans, ps::IcpMethod::Own, ps::GlobalMethod::Joint));
  }
  const auto best = [](const std::vector<Outcome>& v) {
    return *std::min_element(v.begin(), v.end(), [](const Outcome& a, const Outcome& b) {
      return a.seconds < b.seconds;
    });
  };
  const Outcome a = best(own), b = best(pcl), c = best(joint);
  std::printf("%s: %zu scans, best of %d; residuals: median point-to-plane per scan, in units\n",
              conf.c_str(), scans.size(), repeat);
  std::printf("  conf poses: mean residual %.4g\n", mean(a.before));
  std::printf("  %-12s %8s %14s %14s %14s %10s\n", "icp, global", "seconds", "mean residual",
              "worst scan", "off the conf", "turn");
  for (const auto& [name, o] : {std::pair{"own, rounds", a}, std::pair{"pcl, rounds", b},
                                std::pair{"own, joint", c}}) {
    const double worst = *std::max_element(o.residuals.begin(), o.residuals.end());
    const auto [offset, turn] = largest_difference(scans, o.poses, given);
    std::printf("  %-12s %8.2f %14.4g %14.4g %14.4g %9.3f deg\n", name, o.seconds, mean(o.residuals),
                worst, offset, turn);
  }
  std::printf("  pcl / own: time %.2f, median residual %.3f\n", b.seconds / a.seconds,
              median(b.residuals) / median(a.residuals));
  const auto [offset, turn] = largest_difference(scans, a.poses, b.poses);
  std::printf("  own and pcl differ by at most %.4f degrees, %.4g units\n", turn, offset);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"registration_compare: the own and PCL's point-to-plane ICP, side by side"};
  std::vector<std::string> confs{"datasets/stanford_bunny/data/bun.conf"};
  int repeat = 2;
  cli.add_option("CONF", confs, "Stanford .conf files")->capture_default_str();
  cli.add_option("--repeat", repeat, "Runs per method (the fastest counts)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  CLI11_PARSE(cli, argc, argv);
  try {
    for (const std::string& conf : confs) compare(conf, repeat);
  } catch (const powercrust::Error& e) {
    std::fprintf(stderr, "registration_compare: %s\n", e.what());
    return 1;
  }
  return 0;
}
