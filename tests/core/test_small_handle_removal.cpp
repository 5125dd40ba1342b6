// SPDX-License-Identifier: GPL-3.0-or-later
// Options::handle_factor: relabeling one pole removes a handle one ball
// thick; handles of the shape itself must stay.
#include <gtest/gtest.h>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "shapes.h"

namespace powercrust::test {
namespace {

Options with_handle_factor(double factor) {
  Options o;
  o.handle_factor = factor;
  return o;
}

SurfaceTopology topology(const Result& r) {
  return check_surface(r.crust.faces, r.crust.vertices.size());
}

// The torus's own handle is many balls thick (its inner balls overlap
// along the core circle): no single relabeling removes it, so even without
// the size limit nothing changes. (The handles this does remove, on the
// bunny scans, are checked by the scan2solid_bunny test.)
TEST(SmallHandles, TheTorusKeepsItsHandleAtAnySize) {
  const auto samples = torus().sample(4000, Density::Uniform, 5);
  const Result plain = reconstruct(samples, with_handle_factor(2));  // the default
  const Result r = reconstruct(samples, with_handle_factor(1e9));
  for (const Result* run : {&plain, &r}) {
    EXPECT_EQ(run->stats.tunnels_filled + run->stats.bridges_cut, 0u);
    EXPECT_TRUE(topology(*run).closed_oriented_manifold());
    EXPECT_EQ(topology(*run).genus(), 1);
  }
  EXPECT_EQ(r.crust.faces.size(), plain.crust.faces.size());
}

// A sphere has no handle: nothing may be relabeled, whatever the size.
TEST(SmallHandles, ASphereIsLeftAlone) {
  const auto samples = sphere().sample(3000, Density::NonUniform, 3);
  const Result plain = reconstruct(samples);
  const Result r = reconstruct(samples, with_handle_factor(1e9));
  EXPECT_EQ(r.stats.tunnels_filled + r.stats.bridges_cut, 0u);
  EXPECT_EQ(r.crust.faces.size(), plain.crust.faces.size());
  EXPECT_EQ(topology(r).genus(), 0);
}

}  // namespace
}  // namespace powercrust::test
