// SPDX-License-Identifier: GPL-3.0-or-later
// The .conf pose convention, measured on real scans: bun045 placed with
// R(q)^T p + t lands on bun000; the naive R(q) p + t does not.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "bunny_data.h"
#include "powercrust/scan/matches.h"
#include "powercrust/scan/scan_surface.h"

namespace powercrust::scan {
namespace {

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Distance from each listed bun045 sample, placed by `pose`, to bun000.
std::vector<double> distances(const ScanSurface& bun000, const std::vector<Point>& bun045,
                              const std::vector<std::size_t>& samples, const Pose& pose) {
  std::vector<double> out;
  for (std::size_t i : samples) {
    const auto hit = bun000.nearest(pose * bun045[i], 1.0);  // 1 m: always found
    out.push_back(std::sqrt(hit.squared_distance));
  }
  return out;
}

TEST(PoseConvention, ConjugateRotationAlignsBun045WithBun000) {
  const std::vector<Scan> scans = test::load_bunny_scans({"bun000.ply", "bun045.ply"});
  ASSERT_TRUE(scans[0].initial_pose.isApprox(Pose::Identity()));  // bun000 is the reference
  const ScanSurface bun000(scans[0].points);
  const std::vector<Point>& bun045 = scans[1].points;
  const Pose conf = scans[1].initial_pose;  // R(q)^T p + t, as parsed
  Pose naive = conf;
  naive.linear() = conf.linear().transpose();  // R(q) p + t

  // The overlap: bun045 samples within 2 mm of bun000 under the conf pose.
  std::vector<std::size_t> overlap;
  const auto sample = even_subset(bun045.size(), 3000);
  const auto d = distances(bun000, bun045, sample, conf);
  for (std::size_t k = 0; k < sample.size(); ++k)
    if (d[k] < 0.002) overlap.push_back(sample[k]);
  ASSERT_GT(overlap.size(), sample.size() / 2);  // the scans overlap mostly

  const double right = median(distances(bun000, bun045, overlap, conf));
  const double wrong = median(distances(bun000, bun045, overlap, naive));
  RecordProperty("median_nn_conjugate_mm", std::to_string(right * 1e3));
  RecordProperty("median_nn_naive_mm", std::to_string(wrong * 1e3));
  EXPECT_LT(right, 0.001);
  EXPECT_GT(wrong, 0.005);
}

}  // namespace
}  // namespace powercrust::scan
