// SPDX-License-Identifier: GPL-3.0-or-later
// Options::settle_labels: after Fig. 8, a pole outvoted by the evidence of
// its labeled neighbours takes the other label.
#include <gtest/gtest.h>

#include <algorithm>

#include "powercrust/reconstruct.h"
#include "powercrust/surface_check.h"
#include "self_intersections.h"
#include "sharp_shapes.h"

namespace powercrust::test {
namespace {

SurfaceTopology topology(const Result& r) {
  return check_surface(r.crust.faces, r.crust.vertices.size());
}

std::size_t settled_repairs(const Result& r) {
  return static_cast<std::size_t>(std::count_if(r.repairs.begin(), r.repairs.end(), [](const Repair& x) {
    return x.kind == Repair::Kind::LabelSettled;
  }));
}

// Two plates 0.04 thick and 0.04 apart (4 spacings each way). At a corner
// of the gap, a ball in the gap is the second pole of an edge sample whose
// first pole is a big outer ball 100 degrees away: one vote of 0.2 for
// inner, and Fig. 8 labels it before the confused gap balls around it
// that intersect it deeply and end up outer. Of 48 such clouds (seeds
// 1-24, plates 0.7 and 1.0 wide), these three joined their plates there
// into one piece; settled, all 48 are two pieces of genus 0.
TEST(LabelSettling, PlatesJoinedAtACornerByOneOutvotedBallComeApart) {
  struct Cloud {
    double half;
    std::size_t samples;
    unsigned seed;
  };
  for (const Cloud c : {Cloud{0.5, 51020, 10}, Cloud{0.5, 51020, 21}, Cloud{0.35, 25000, 23}}) {
    const Result r = reconstruct(sampled_plates(c.half, c.samples, c.seed).samples, Options{});
    const SurfaceTopology t = topology(r);
    EXPECT_TRUE(t.closed_oriented_manifold()) << "seed " << c.seed;
    EXPECT_EQ(t.components, 2u) << "seed " << c.seed;
    EXPECT_EQ(t.genus(), 0) << "seed " << c.seed;
    EXPECT_EQ(self_intersections(r.crust).pairs, 0u) << "seed " << c.seed;
    EXPECT_GT(r.stats.labels_settled, 0u) << "seed " << c.seed;
    EXPECT_EQ(settled_repairs(r), r.stats.labels_settled) << "seed " << c.seed;
  }
}

// Off, nothing is settled on the cloud the default settles (seed 10 above).
TEST(LabelSettling, OffSettlesNothing) {
  Options o;
  o.settle_labels = false;
  const Result r = reconstruct(sampled_plates(0.5, 51020, 10).samples, o);
  EXPECT_EQ(r.stats.labels_settled, 0u);
  EXPECT_EQ(settled_repairs(r), 0u);
  EXPECT_TRUE(topology(r).closed_oriented_manifold());
}

}  // namespace
}  // namespace powercrust::test
