// SPDX-License-Identifier: GPL-3.0-or-later
// The pairwise refinement in PCL's own terms: point-to-plane ICP
// (pcl::IterativeClosestPointWithNormals, linear least squares) with PCL's
// correspondence rejectors, scheduled like the project's own ICP (icp.cpp):
// a wide first gate that follows the matches in, then the overlap gate.
#include "powercrust/scan/icp.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <pcl/point_types.h>
#include <pcl/registration/correspondence_rejection_median_distance.h>
#include <pcl/registration/correspondence_rejection_surface_normal.h>
#include <pcl/registration/icp.h>

namespace powercrust::scan {
namespace {

using Cloud = pcl::PointCloud<pcl::PointNormal>;
// PCL keeps the iteration and match counts protected.
class Icp : public pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal> {
 public:
  int iterations() const { return nr_iterations_; }
  std::size_t matches() const { return correspondences_->size(); }
};

// About 5000 of a scan's samples are enough for its line of sight and for
// the middle of the scans.
std::size_t thin_step(std::size_t size) { return std::max<std::size_t>(1, size / 5000); }

// PCL's normal rejector compares signed normals, the scans' PCA normals have
// no sign. A range scan sees each of its samples from one side, so its
// normals cluster about the line of sight: the dominant axis of their
// scatter. Facing every normal along it orients the scan consistently.
Eigen::Vector3d sight_axis(const ScanSurface& s) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  const std::size_t step = thin_step(s.size());
  for (std::size_t i = 0; i < s.size(); i += step) scatter += s.normal(i) * s.normal(i).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  return solver.eigenvectors().col(2);  // eigenvalues ascend
}

struct Facing {
  Eigen::Vector3d axis;  // scan frame; normals are turned to agree with it
  double sign = 1;       // +1 when that makes them point out of the object
};

Eigen::Vector3d faced(const ScanSurface& s, const Facing& f, std::size_t i) {
  const Eigen::Vector3d& n = s.normal(i);
  return n.dot(f.axis) >= 0 ? f.sign * n : -f.sign * n;
}

// Whether the line of sight's two ends is the outside: most normals of a
// scan point away from the middle of the object (a majority, not every
// one: a scan into a deep concavity could be outvoted).
Facing facing(const ScanSurface& s, const Pose& pose, const Point& middle) {
  Facing f{sight_axis(s)};
  const std::size_t step = thin_step(s.size());
  long votes = 0;
  for (std::size_t i = 0; i < s.size(); i += step)
    votes += (pose.linear() * faced(s, f, i)).dot(pose * s.point(i) - middle) >= 0 ? 1 : -1;
  if (votes < 0) f.sign = -1;
  return f;
}

Point middle_of(const ScanGeometry& scans, const std::vector<std::size_t>& involved) {
  Point sum = Point::Zero();
  double count = 0;
  for (std::size_t s : involved) {
    const ScanSurface& surface = scans.surfaces[s];
    const std::size_t step = thin_step(surface.size());
    for (std::size_t i = 0; i < surface.size(); i += step, ++count)
      sum += scans.poses[s] * surface.point(i);
  }
  return sum / std::max(count, 1.0);
}

// Coordinates relative to `origin`, so that floats keep the scan's detail.
// Only samples inside `keep` (world frame) are taken.
void append(Cloud& cloud, const ScanGeometry& scans, std::size_t s, const Facing& f,
            const Point& origin, const std::vector<std::size_t>* indices,
            const Eigen::AlignedBox3d& keep) {
  const ScanSurface& surface = scans.surfaces[s];
  const Pose& pose = scans.poses[s];
  const auto add = [&](std::size_t i) {
    const Point world = pose * surface.point(i);
    if (!keep.contains(world)) return;
    const Eigen::Vector3f p = (world - origin).cast<float>();
    const Eigen::Vector3f n = (pose.linear() * faced(surface, f, i)).cast<float>();
    pcl::PointNormal q;
    q.x = p.x(), q.y = p.y(), q.z = p.z();
    q.normal_x = n.x(), q.normal_y = n.y(), q.normal_z = n.z();
    cloud.push_back(q);
  };
  if (indices) {
    for (std::size_t i : *indices) add(i);
  } else {
    for (std::size_t i = 0; i < surface.size(); ++i) add(i);
  }
}

void add_rejectors(Icp& icp, const IcpSettings& settings, bool follow_median) {
  icp.clearCorrespondenceRejectors();
  auto normals = std::make_shared<pcl::registration::CorrespondenceRejectorSurfaceNormal>();
  normals->setThreshold(settings.min_normal_cos);
  icp.addCorrespondenceRejector(normals);
  if (!follow_median) return;
  // PCL's distances are squared: 9 x the median squared is 3 x the median,
  // the own ICP's shrinking gate.
  auto median = std::make_shared<pcl::registration::CorrespondenceRejectorMedianDistance>();
  median->setMedianFactor(9);
  icp.addCorrespondenceRejector(median);
}

double radius_about(const Cloud& cloud) {
  double r = 0;
  for (const auto& p : cloud) r = std::max(r, double(p.getVector3fMap().norm()));
  return std::max(r, 1e-12);
}

// The source's samples and its neighbours' samples, faced, about the
// samples' centroid.
struct IcpClouds {
  Cloud::Ptr moving{new Cloud}, fixed{new Cloud};
  Point origin = Point::Zero();
};

IcpClouds icp_clouds(const ScanGeometry& scans, std::size_t source,
                     const std::vector<std::size_t>& samples,
                     const std::vector<std::size_t>& targets, double first_gate) {
  std::vector<std::size_t> involved = targets;
  involved.push_back(source);
  const Point middle = middle_of(scans, involved);
  IcpClouds c;
  Eigen::AlignedBox3d near;
  for (std::size_t i : samples) {
    const Point p = scans.poses[source] * scans.surfaces[source].point(i);
    c.origin += p;
    near.extend(p);
  }
  c.origin /= double(std::max<std::size_t>(samples.size(), 1));
  // No target sample beyond the first gate of the source can ever match:
  // leaving them out keeps PCL's k-d tree of the targets small.
  const Point margin = Point::Constant(first_gate);
  near = Eigen::AlignedBox3d(near.min() - margin, near.max() + margin);
  const Eigen::AlignedBox3d everywhere(Point::Constant(-HUGE_VAL), Point::Constant(HUGE_VAL));
  append(*c.moving, scans, source, facing(scans.surfaces[source], scans.poses[source], middle),
         c.origin, &samples, everywhere);
  for (std::size_t t : targets)
    append(*c.fixed, scans, t, facing(scans.surfaces[t], scans.poses[t], middle), c.origin,
           nullptr, near);
  return c;
}

}  // namespace

IcpOutcome align_scan_pcl(const ScanGeometry& scans, std::size_t source,
                          const std::vector<std::size_t>& samples,
                          const std::vector<std::size_t>& targets, const IcpSettings& settings) {
  const IcpClouds clouds = icp_clouds(scans, source, samples, targets, settings.start_distance);
  const Cloud::Ptr& moving = clouds.moving;
  const Cloud::Ptr& fixed = clouds.fixed;
  const Point& origin = clouds.origin;
  IcpOutcome out;
  out.pose = scans.poses[source];
  if (moving->size() < 6 || fixed->size() < 6) return out;

  Icp icp;
  icp.setInputSource(moving);
  icp.setInputTarget(fixed);
  icp.setMaximumIterations(settings.max_iterations);
  // Settled when a step moves no sample more than min_motion (as icp.cpp).
  const double reach = radius_about(*moving);
  icp.setTransformationEpsilon(settings.min_motion * settings.min_motion);
  icp.setTransformationRotationEpsilon(std::cos(std::min(1.0, settings.min_motion / reach)));
  Eigen::Matrix4f guess = Eigen::Matrix4f::Identity();
  Cloud aligned;
  for (int stage = 0; stage < 2; ++stage) {
    add_rejectors(icp, settings, stage == 0);
    icp.setMaxCorrespondenceDistance(stage == 0 ? settings.start_distance : settings.end_distance);
    icp.align(aligned, guess);
    guess = icp.getFinalTransformation();
    out.iterations += icp.iterations();
  }
  out.matches = icp.matches();
  // The motion found is about `origin`; carry it to the world frame.
  Pose step = Pose::Identity();
  step.matrix() = guess.cast<double>();
  out.pose = Eigen::Translation3d(origin) * step * Eigen::Translation3d(-origin) * out.pose;
  return out;
}

}  // namespace powercrust::scan
