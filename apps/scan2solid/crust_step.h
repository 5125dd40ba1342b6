// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The merged scans to the power crust through pcl::PowerCrust, as any PCL
// chain calls it: the app is the module's showcase. PCL stays in the .cpp.
#include <memory>
#include <vector>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace scan2solid::app {

struct CrustOutput {
  std::shared_ptr<const powercrust::Result> result;
  powercrust::mesh::PolyMesh solid;  // the crust, with its medial-axis properties
  // The samples and normals handed to the class, as its float cloud holds
  // them: what --samples writes, so that the powercrust app, reading them
  // with the same options, builds the same solid (the Result's samples are
  // the ones left after its noise handling, which would run again).
  std::vector<powercrust::Point> samples, normals;
};

// `normals`: empty, or one per merged point (zero = unknown), given to the
// class as pcl::PointNormal (Options::normal_use decides on them).
// Throws powercrust::Error with the class's last error, or
// powercrust::Cancelled when the progress callback cancelled the run.
CrustOutput crust_of_merged_scans(const std::vector<powercrust::Point>& merged,
                                  const std::vector<powercrust::Point>& normals,
                                  const powercrust::Options& options,
                                  const powercrust::ProgressCallback& progress);

}  // namespace scan2solid::app
