// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The scan module in PCL's terms, for a PCL processing chain:
//
//   std::vector<powercrust::scan::CloudScan> scans = ...;   // pcl::PointCloud<pcl::PointXYZ>
//   powercrust::scan::PipelineOptions options;
//   options.find_poses = true;                               // no poses known
//   auto out = powercrust::scan::align_and_merge(scans, options);
//   pcl::PowerCrust<pcl::PointNormal> crust;                 // modules/pcl
//   crust.setInputCloud(out.merged);
//
// Per scan: statistical outlier removal (pcl::StatisticalOutlierRemoval),
// poses found from FPFH features (pcl::FPFHEstimation,
// pcl::SampleConsensusPrerejective) when asked, point-to-plane
// refinement, the global step, the voxel merge. The only header of the
// module that includes PCL.
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "powercrust/scan/pipeline.h"

namespace powercrust::scan {

struct CloudScan {
  std::string name;  // for reports
  // The scan's own frame; NaN points are skipped. An organised cloud (a
  // range image: height > 1) gives its normals from the pixel grid.
  pcl::PointCloud<pcl::PointXYZ>::ConstPtr cloud;
  Pose pose = Pose::Identity();  // scan frame -> world (a guess; ignored with find_poses)
};

struct ChainResult {
  // The merged samples (world frame) with unit normals: the scans' own,
  // facing their scanners (PipelineResult::normals), where known; else PCA
  // over 16 neighbours, turned away from the cloud's centroid (right for
  // bodies that are star-shaped about it).
  pcl::PointCloud<pcl::PointNormal>::Ptr merged;
  std::vector<Pose> poses;  // final, per scan (left-out scans: see report)
  PipelineReport report;
};

// Throws powercrust::Error on an empty list, a null or too small cloud.
ChainResult align_and_merge(const std::vector<CloudScan>& scans,
                            const PipelineOptions& options = {},
                            const StageProgress& progress = {});

// A cloud's finite points and, for an organised cloud, their normals from
// its pixel grid (range_grid_normals.h; none for an unorganised one).
ScanPoints scan_points_of(const pcl::PointCloud<pcl::PointXYZ>& cloud);

// Points to a PointNormal cloud with normals as in ChainResult::merged
// (`known`: empty, or one per point, zero where unknown).
pcl::PointCloud<pcl::PointNormal>::Ptr point_normal_cloud(const std::vector<Point>& points,
                                                          const std::vector<Point>& known = {});

}  // namespace powercrust::scan
