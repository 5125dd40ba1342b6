// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Coarse alignment of two scans with no pose to start from: FPFH local
// features (pcl::FPFHEstimation) on a voxel-downsampled copy of each scan,
// matched by pcl::SampleConsensusPrerejective (RANSAC over feature matches
// that rejects samples whose edge lengths disagree). PCL stays in the .cpp.
#include <cstddef>
#include <memory>
#include <vector>

#include "powercrust/scan/scan_pose.h"

namespace powercrust::scan {

// Lengths are multiples of the feature voxel, which pose_search.h derives
// from the scans' sample spacing and size, so they hold for any unit.
struct CoarseOptions {
  std::size_t feature_points = 2000;  // about this many downsampled points per scan
  double normal_radius = 2.5;         // x voxel: tangent plane fit
  double feature_radius = 6;          // x voxel: FPFH neighbourhood
  int iterations = 1000;              // RANSAC samples per pair
  int correspondence_randomness = 5;  // a sample picks among this many nearest features
  double similarity = 0.9;            // prerejection: edge length ratio
  double inlier_distance = 1.5;       // x voxel
  double min_inlier_fraction = 0.05;  // of the source's downsampled points
  unsigned seed = 1;                  // PCL's RANSAC draws from rand(): reproducible runs
};

// One scan's downsampled points, normals and FPFH signatures (scan frame).
class ScanFeatures {
 public:
  ScanFeatures(const std::vector<Point>& points, double voxel, const CoarseOptions& options);
  ~ScanFeatures();
  ScanFeatures(ScanFeatures&&) noexcept;
  ScanFeatures& operator=(ScanFeatures&&) noexcept;
  std::size_t size() const;
  struct Data;
  const Data& data() const { return *data_; }

 private:
  std::unique_ptr<Data> data_;
};

struct CoarseMatch {
  bool found = false;
  Pose source_to_target = Pose::Identity();  // source frame -> target frame
  double inlier_fraction = 0;                // of the source's downsampled points
};

CoarseMatch coarse_align(const ScanFeatures& source, const ScanFeatures& target, double voxel,
                         const CoarseOptions& options);

// The unit normals of a single range scan all face its scanner. Given
// unoriented normals, turns them to one side: the dominant normal axis,
// signed so that the scan bulges towards it (the middle of what a scanner
// sees of a body is nearer the scanner than its rim). Scans of the same
// body then agree on outside, which FPFH needs.
void orient_towards_viewer(const std::vector<Point>& points, std::vector<Eigen::Vector3d>& normals);

}  // namespace powercrust::scan
