// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/console/print.h>
#include <pcl/point_types.h>

#include "pcl/surface/power_crust.h"
#include "powercrust/error.h"
#include "powercrust/mesh/poly_mesh.h"
#include "powercrust/pcl/result_conversion.h"
#include "powercrust/reconstruct.h"

namespace powercrust {

template <typename PointInT>
void PowerCrust<PointInT>::setDeepIntersectionAngle(double alpha) {
  options_.deep_intersection_cos = -std::cos(alpha);
}

template <typename PointInT>
double PowerCrust<PointInT>::getDeepIntersectionAngle() const {
  return std::acos(-options_.deep_intersection_cos);
}

template <typename PointInT>
void PowerCrust<PointInT>::fail(const std::string& message) {
  result_.reset();  // getters must not hand out a previous run's data
  last_error_ = message;
  PCL_ERROR("[pcl::%s::reconstruct] %s\n", getClassName().c_str(), message.c_str());
}

// Samples = the finite points among the indexed ones (PCL clouds that are
// not dense carry NaN placeholders). An index past the cloud is an error,
// not undefined behaviour: PCL's initCompute does not check them.
template <typename PointInT>
void PowerCrust<PointInT>::samples(std::vector<Point>& out, std::vector<Point>& normals) const {
  out.reserve(this->indices_->size());
  for (const auto i : *this->indices_) {
    // Through long long: pcl::index_t is signed or not depending on PCL's build.
    const long long index = static_cast<long long>(i);
    if (index < 0 || static_cast<std::size_t>(index) >= this->input_->size())
      throw Error("point index " + std::to_string(index) + " is outside the cloud of " +
                  std::to_string(this->input_->size()) + " points");
    const PointInT& p = (*this->input_)[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
    out.emplace_back(p.x, p.y, p.z);
    // A NaN normal (PCL's mark for "could not estimate") counts as unknown.
    if constexpr (pcl::traits::has_normal_v<PointInT>)
      normals.emplace_back(p.normal_x, p.normal_y, p.normal_z);
  }
}

// Errors go to PCL_ERROR and getLastError(), never out as exceptions: PCL
// pipelines test the output, not try blocks.
template <typename PointInT>
bool PowerCrust<PointInT>::run() {
  result_.reset();
  last_error_.clear();
  try {
    std::vector<Point> points, normals;
    samples(points, normals);
    result_ = std::make_shared<const Result>(
        powercrust::reconstruct_with_normals(points, normals, options_, progress_));
    return true;
  } catch (const std::exception& e) {
    fail(e.what());
  } catch (...) {
    fail("unknown error");
  }
  return false;
}

template <typename PointInT>
void PowerCrust<PointInT>::reconstruct(pcl::PolygonMesh& output) {
  if (!this->input_) {
    fail("no input cloud was given");
    pcl_io::clear(output);
    return;
  }
  pcl::SurfaceReconstruction<PointInT>::reconstruct(output);
}

template <typename PointInT>
void PowerCrust<PointInT>::reconstruct(pcl::PointCloud<PointInT>& points,
                                       std::vector<pcl::Vertices>& polygons) {
  if (!this->input_) {
    fail("no input cloud was given");
    points.clear();
    polygons.clear();
    return;
  }
  pcl::SurfaceReconstruction<PointInT>::reconstruct(points, polygons);
}

template <typename PointInT>
bool PowerCrust<PointInT>::reconstruct(mesh::PolyMesh& output) {
  output.clear();
  if (!this->input_) {
    fail("no input cloud was given");
    return false;
  }
  if (!this->initCompute()) {
    fail("the input cloud or its indices could not be prepared");
    return false;
  }
  bool ok = run();
  if (ok) {
    try {
      output = mesh::crust_mesh(*result_);
    } catch (const std::exception& e) {  // out of memory, mostly
      fail(e.what());
      output.clear();
      ok = false;
    }
  }
  this->deinitCompute();
  return ok;
}

template <typename PointInT>
void PowerCrust<PointInT>::performReconstruction(pcl::PolygonMesh& output) {
  if (run()) pcl_io::crust_to_polygon_mesh(*result_, output);
  else pcl_io::clear(output);
}

template <typename PointInT>
void PowerCrust<PointInT>::performReconstruction(pcl::PointCloud<PointInT>& points,
                                                 std::vector<pcl::Vertices>& polygons) {
  points.clear();
  polygons.clear();
  if (!run()) return;
  const Crust& crust = result_->crust;
  points.resize(crust.vertices.size());
  for (std::size_t v = 0; v < crust.vertices.size(); ++v) {
    points[v].x = float(crust.vertices[v].x());
    points[v].y = float(crust.vertices[v].y());
    points[v].z = float(crust.vertices[v].z());
  }
  polygons.resize(crust.faces.size());
  for (std::size_t f = 0; f < crust.faces.size(); ++f)
    polygons[f].vertices.assign(crust.faces.begin(f), crust.faces.end(f));
}

template <typename PointInT>
void PowerCrust<PointInT>::getMedialAxis(pcl::PolygonMesh& medial_axis) const {
  if (result_) pcl_io::medial_axis_to_polygon_mesh(*result_, medial_axis);
  else pcl_io::clear(medial_axis);
}

template <typename PointInT>
void PowerCrust<PointInT>::getMedialAxis(mesh::PolyMesh& medial_axis) const {
  medial_axis.clear();
  if (result_) medial_axis = mesh::medial_axis_mesh(*result_);
}

template <typename PointInT>
void PowerCrust<PointInT>::getPoles(pcl::PointCloud<pcl::PointXYZI>& poles,
                                    std::vector<PoleLabel>* labels) const {
  poles.clear();
  if (labels) labels->clear();
  if (result_) pcl_io::poles_to_cloud(*result_, poles, labels);
}

}  // namespace powercrust
