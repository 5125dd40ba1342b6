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
