// SPDX-License-Identifier: GPL-3.0-or-later
// Progress and cancellation: every phase is framed by 0 and 1, the long
// phases report from inside their loops, and a callback that throws
// Cancelled ends the run in any phase, leaving the library able to run again
// with the same result.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <vector>

#include "powercrust/error.h"
#include "powercrust/reconstruct.h"

namespace powercrust {
namespace {

const std::vector<Point>& sphere() {
  static const std::vector<Point> points = [] {
    std::mt19937 rng(9);
    std::normal_distribution<double> g;
    std::vector<Point> p;
    for (int i = 0; i < 30000; ++i) p.push_back(Point(g(rng), g(rng), 0.6 * g(rng)).normalized());
    return p;
  }();
  return points;
}

Options with_refinement() {
  Options o;
  o.offset = 0.01;  // a second power diagram, in Phase::Refinement
  return o;
}

struct Report {
  Phase phase;
  double fraction;
};

std::vector<Report> record(const Options& o) {
  std::vector<Report> reports;
  reconstruct(sphere(), o, [&](Phase p, double f) { reports.push_back({p, f}); });
  return reports;
}

TEST(Cancellation, EveryPhaseStartsAtZeroAndEndsAtOne) {
  const std::vector<Report> reports = record(with_refinement());
  std::map<Phase, std::vector<double>> by_phase;
  for (const Report& r : reports) by_phase[r.phase].push_back(r.fraction);
  for (const auto& [phase, fractions] : by_phase) {
    SCOPED_TRACE(phase_name(phase));
    EXPECT_EQ(fractions.front(), 0.0);
    EXPECT_EQ(fractions.back(), 1.0);
    for (std::size_t i = 1; i + 1 < fractions.size(); ++i) {
      EXPECT_GT(fractions[i], 0.0);
      EXPECT_LT(fractions[i], 1.0);
      EXPECT_GE(fractions[i], fractions[i - 1]);
    }
  }
  EXPECT_EQ(by_phase.count(Phase::Refinement), 1u);
}

// Frequent enough to stop a 1M-point run within 0.5 s: the triangulations
// report every 4096 insertions, the loops over cells every 65536 steps.
// (On one thread: with two, the Delaunay triangulation starts during the
// noise estimate, and the run passes on its reports while it waits.)
TEST(Cancellation, LongPhasesReportFromInside) {
  std::map<Phase, int> inner;
  Options o = with_refinement();
  o.threads = 1;
  for (const Report& r : record(o))
    inner[r.phase] += r.fraction > 0.0 && r.fraction < 1.0;
  EXPECT_GE(inner[Phase::Delaunay], int(sphere().size() / 4096));
  EXPECT_GE(inner[Phase::Poles], 8);
  // Pole thinning leaves this sphere fewer than 4096 balls: no insertion
  // chunk, only the reports between the diagram's steps.
  EXPECT_GE(inner[Phase::PowerDiagram], 2);
  EXPECT_GE(inner[Phase::Refinement], 2);
  EXPECT_GE(inner[Phase::Crust], 4);
}

// A run cancelled at its first report inside (or at the end of) `stop`
// throws Cancelled and reports nothing after it.
void expect_cancel_in(Phase stop, const Options& o) {
  SCOPED_TRACE(phase_name(stop));
  bool after_stop = false;
  EXPECT_THROW(reconstruct(sphere(), o,
                           [&](Phase p, double f) {
                             EXPECT_FALSE(after_stop) << "a report after the cancel";
                             if (p == stop && f > 0.0) {
                               after_stop = true;
                               throw Cancelled();
                             }
                           }),
               Cancelled);
}

TEST(Cancellation, ThrowingCancelledStopsEveryPhaseAndTheNextRunIsTheSame) {
  const Options o = with_refinement();
  const Result reference = reconstruct(sphere(), o);
  for (Phase stop : {Phase::Preparing, Phase::Delaunay, Phase::Poles, Phase::PowerDiagram,
                     Phase::Labeling, Phase::Refinement, Phase::Crust, Phase::PowerShape})
    expect_cancel_in(stop, o);
  const Result again = reconstruct(sphere(), o, [](Phase, double) {});
  EXPECT_EQ(again.crust.vertices, reference.crust.vertices);
  EXPECT_EQ(again.crust.faces.indices, reference.crust.faces.indices);
}

// With two threads the Delaunay triangulation starts while the noise
// estimate runs: a cancel then, or while the run waits for it, stops it too.
TEST(Cancellation, TheEarlyTriangulationStopsWithTheRun) {
  Options o;
  o.threads = 2;
  const Result reference = reconstruct(sphere(), o);
  for (Phase stop : {Phase::Preparing, Phase::Delaunay}) expect_cancel_in(stop, o);
  o.threads = 1;
  const Result sequential = reconstruct(sphere(), o);
  EXPECT_EQ(sequential.crust.vertices, reference.crust.vertices);
  EXPECT_EQ(sequential.crust.faces.indices, reference.crust.faces.indices);
}

TEST(Cancellation, CancelledIsAnError) {
  try {
    reconstruct(sphere(), {}, [](Phase, double) { throw Cancelled(); });
    FAIL() << "no exception";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cancelled");
  }
}

}  // namespace
}  // namespace powercrust
