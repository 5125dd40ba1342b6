// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// pcl::PowerCrust: the power crust (Amenta, Choi, Kolluri 2001) as a PCL
// surface reconstruction method, used like pcl::Poisson or
// pcl::GreedyProjectionTriangulation:
//
//   pcl::PowerCrust<pcl::PointXYZ> pc;
//   pc.setInputCloud(cloud);          // setIndices(...) is respected
//   pcl::PolygonMesh mesh;
//   pc.reconstruct(mesh);             // closed polygon surface
//   powercrust::mesh::PolyMesh om;
//   pc.reconstruct(om);               // OpenMesh, with medial-axis properties
//
// It needs no search tree. Explicitly instantiated for the common PCL point
// types (see power_crust.cpp); for others include
// <pcl/surface/impl/power_crust.hpp>.
#include <memory>
#include <string>
#include <vector>

#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/reconstruction.h>

#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust {

template <typename PointInT>
class PowerCrust : public pcl::SurfaceReconstruction<PointInT> {
 public:
  using Ptr = std::shared_ptr<PowerCrust<PointInT>>;
  using ConstPtr = std::shared_ptr<const PowerCrust<PointInT>>;
  using pcl::SurfaceReconstruction<PointInT>::reconstruct;

  PowerCrust() { this->check_tree_ = false; }

  // All parameters at once; see powercrust/options.h for their meaning.
  void setOptions(const Options& options) { options_ = options; }
  const Options& getOptions() const { return options_; }

  // Deep intersection of polar balls (paper §5.2): alpha in radians, or
  // directly -cos(alpha). The paper's default alpha = arccos(-0.4).
  void setDeepIntersectionAngle(double alpha);
  double getDeepIntersectionAngle() const;
  void setDeepIntersectionCosine(double minus_cos_alpha) {
    options_.deep_intersection_cos = minus_cos_alpha;
  }
  double getDeepIntersectionCosine() const { return options_.deep_intersection_cos; }
  void setBoxScale(double scale) { options_.box_scale = scale; }
  double getBoxScale() const { return options_.box_scale; }
  void setWeldTolerance(double fraction_of_diagonal) {
    options_.weld_tolerance = fraction_of_diagonal;
  }
  double getWeldTolerance() const { return options_.weld_tolerance; }
  // Options::pole_thinning: 0 keeps every pole (the paper as written).
  void setPoleThinning(double fraction_of_spacing) { options_.pole_thinning = fraction_of_spacing; }
  double getPoleThinning() const { return options_.pole_thinning; }
  // The practical parts of §6-7 and small handles; each field is
  // documented in powercrust/options.h. 0 (false) turns a part off.
  // Options::noise_auto (the default): the noise handling is measured from
  // the cloud and added to the fields below; false = those fields exactly.
  // What was measured and what ran: getResult()->noise, ->options_used.
  void setNoiseAuto(bool automatic) { options_.noise_auto = automatic; }
  bool getNoiseAuto() const { return options_.noise_auto; }
  void setNoiseLambda(double lambda) { options_.noise_lambda = lambda; }
  double getNoiseLambda() const { return options_.noise_lambda; }
  // powercrust::enable_noise_handling: the test, outlier removal, smoothing
  // (and no estimate: the noise level is the caller's).
  void setNoiseHandling(double lambda = 0.2) { enable_noise_handling(options_, lambda); }
  void setOutlierFactor(double factor) { options_.outlier_factor = factor; }
  double getOutlierFactor() const { return options_.outlier_factor; }
  void setSmoothing(unsigned neighbors, unsigned rounds = 2) {
    options_.smoothing_neighbors = neighbors;
    options_.smoothing_rounds = rounds;
  }
  unsigned getSmoothingNeighbors() const { return options_.smoothing_neighbors; }
  unsigned getSmoothingRounds() const { return options_.smoothing_rounds; }
  void setSharpCorners(bool sharp) { options_.sharp_corners = sharp; }
  bool getSharpCorners() const { return options_.sharp_corners; }
  void setHoleFactor(double factor) { options_.hole_factor = factor; }
  double getHoleFactor() const { return options_.hole_factor; }
  void setHoleIntersectionCosine(double c) { options_.hole_intersection_cos = c; }
  double getHoleIntersectionCosine() const { return options_.hole_intersection_cos; }
  void setOffset(double signed_distance) { options_.offset = signed_distance; }
  double getOffset() const { return options_.offset; }
  void setSimplification(double epsilon, double delta) {
    options_.simplify_epsilon = epsilon;
    options_.simplify_delta = delta;
  }
  double getSimplificationEpsilon() const { return options_.simplify_epsilon; }
  double getSimplificationDelta() const { return options_.simplify_delta; }
  void setLabelSettling(bool settle) { options_.settle_labels = settle; }
  bool getLabelSettling() const { return options_.settle_labels; }
  // Options::normal_use: for point types with normal_x/y/z (pcl::PointNormal,
  // ...), the cloud's normals are evidence for the labeling when they are
  // oriented (auto checks: getResult()->normals). Normals from
  // pcl::NormalEstimation face its view point: oriented for one scan,
  // often not for a merged cloud (auto then ignores them).
  void setNormalUse(Options::NormalUse use) { options_.normal_use = use; }
  Options::NormalUse getNormalUse() const { return options_.normal_use; }
  void setHandleFactor(double factor) { options_.handle_factor = factor; }
  double getHandleFactor() const { return options_.handle_factor; }
  void setMinComponentVolume(double fraction_of_largest) {
    options_.min_component_volume = fraction_of_largest;
  }
  double getMinComponentVolume() const { return options_.min_component_volume; }
  void setKeepVoids(bool keep) { options_.keep_voids = keep; }
  bool getKeepVoids() const { return options_.keep_voids; }
  // Where each kept handle is thinnest: getResult()->handles.
  void setLocateHandles(bool locate) { options_.locate_handles = locate; }
  bool getLocateHandles() const { return options_.locate_handles; }
  void setRepairSelfIntersections(bool repair) { options_.repair_self_intersections = repair; }
  bool getRepairSelfIntersections() const { return options_.repair_self_intersections; }
  void setNumberOfThreads(unsigned threads) { options_.threads = threads; }
  unsigned getNumberOfThreads() const { return options_.threads; }
  // Called as the library advances (powercrust/progress.h). To cancel a run
  // (a GUI's Stop button, Ctrl-C), throw powercrust::Cancelled from it: the
  // run ends at the library's next report, reconstruct() gives an empty
  // output and getLastError() is "cancelled".
  void setProgressCallback(ProgressCallback callback) { progress_ = std::move(callback); }

  // Guards against a missing input cloud (PCL's base dereferences it).
  void reconstruct(pcl::PolygonMesh& output) override;
  void reconstruct(pcl::PointCloud<PointInT>& points,
                   std::vector<pcl::Vertices>& polygons) override;
  // The crust as an OpenMesh PolyMesh with the medial-axis properties of
  // powercrust/mesh/poly_mesh.h. Returns false (and an empty mesh) on error.
  bool reconstruct(mesh::PolyMesh& output);

  // Of the last successful reconstruction: the medial axis (power shape),
  // the poles (intensity = ball radius), the full result.
  void getMedialAxis(pcl::PolygonMesh& medial_axis) const;
  void getMedialAxis(mesh::PolyMesh& medial_axis) const;
  void getPoles(pcl::PointCloud<pcl::PointXYZI>& poles,
                std::vector<PoleLabel>* labels = nullptr) const;
  const Result* getResult() const { return result_.get(); }
  // The same result, kept alive after this object is gone.
  std::shared_ptr<const Result> getSharedResult() const { return result_; }
  // Why the last reconstruction failed, empty after a success.
  const std::string& getLastError() const { return last_error_; }

 protected:
  std::string getClassName() const override { return "PowerCrust"; }
  void performReconstruction(pcl::PolygonMesh& output) override;
  void performReconstruction(pcl::PointCloud<PointInT>& points,
                             std::vector<pcl::Vertices>& polygons) override;

 private:
  bool run();
  // The finite points among the indexed ones, and their normals when the
  // point type has them.
  void samples(std::vector<Point>& points, std::vector<Point>& normals) const;
  void fail(const std::string& message);

  Options options_;
  ProgressCallback progress_;
  std::shared_ptr<const Result> result_;
  std::string last_error_;
};

}  // namespace powercrust

namespace pcl {
template <typename PointInT>
using PowerCrust = powercrust::PowerCrust<PointInT>;
}  // namespace pcl

#define POWERCRUST_PCL_POINT_TYPES(F)                                                     \
  F(pcl::PointXYZ) F(pcl::PointXYZI) F(pcl::PointXYZL) F(pcl::PointXYZRGB)                \
  F(pcl::PointXYZRGBA) F(pcl::PointXYZRGBL) F(pcl::PointNormal) F(pcl::PointXYZRGBNormal) \
  F(pcl::PointXYZINormal) F(pcl::PointXYZLNormal) F(pcl::PointWithViewpoint)

#ifndef POWERCRUST_PCL_INSTANTIATING
#define POWERCRUST_PCL_EXTERN(T) extern template class powercrust::PowerCrust<T>;
POWERCRUST_PCL_POINT_TYPES(POWERCRUST_PCL_EXTERN)
#undef POWERCRUST_PCL_EXTERN
#endif
