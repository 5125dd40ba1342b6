// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "powercrust/options.h"
#include "powercrust/progress.h"
#include "powercrust/result.h"

namespace powercrust::internal {

constexpr std::int32_t kNoPole = -1;

// The poles of §5.1: distinct Voronoi vertices chosen as a pole by at least
// one sample, with their polar balls.
struct PoleSet {
  std::vector<Point> centers;
  std::vector<double> radii;
  // The polar ball's Delaunay tetrahedron has a box corner as a vertex: the
  // labeling's starting evidence for "outer" (Fig. 8).
  std::vector<std::uint8_t> touches_box;
  // The samples on each polar ball's surface: the four vertices of its
  // Delaunay tetrahedron (kNoPole for a box corner).
  std::vector<std::array<std::int32_t, 4>> ball_samples;
  // Per sample: the distance to its nearest other sample.
  std::vector<double> sample_spacing;
  // Per sample: its first and second pole (kNoPole where it has none).
  std::vector<std::array<std::int32_t, 2>> sample_poles;
  // Per pole, the samples that chose it (CSR, as in Result).
  std::vector<Index> sample_offsets;
  std::vector<Index> samples;
  std::size_t delaunay_cells = 0;
  std::size_t discarded_by_noise_test = 0;  // Voronoi vertices no sample kept as a pole
  std::size_t samples_without_poles = 0;
  std::size_t thinned = 0;  // contained in a larger pole (pole_thinning)

  std::size_t size() const { return centers.size(); }
};

// The Delaunay step begun early, on a thread of its own: reconstruct()
// starts it while the noise estimate runs (given a second thread), and
// compute_poles takes it over. The samples must stay as they are until
// then; stop() (and the destructor) end the triangulation and wait for its
// thread, after which compute_poles triangulates itself.
class EarlyDelaunay {
 public:
  EarlyDelaunay(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                double box_scale);
  ~EarlyDelaunay();
  EarlyDelaunay(const EarlyDelaunay&) = delete;
  EarlyDelaunay& operator=(const EarlyDelaunay&) = delete;

  void stop();
  struct State;  // delaunay_poles.cpp
  State& state() { return *state_; }

 private:
  static bool run(State& state);  // on the thread: true if it finished
  std::unique_ptr<State> state_;
};

// Delaunay triangulation of samples plus the corners of a box box_scale times
// the samples' bounding box (or `early`'s, if it triangulated these
// samples), then the two poles of every sample. `constructed`: per sample,
// 1 for an added edge or corner point (constructed_samples), or empty.
PoleSet compute_poles(const std::vector<Point>& samples, const Eigen::AlignedBox3d& bounds,
                      const Options& options, const ProgressCallback& progress,
                      EarlyDelaunay* early = nullptr,
                      const std::vector<std::uint8_t>& constructed = {});

// Fills sample_offsets/samples from sample_poles.
void index_pole_samples(PoleSet& poles);

}  // namespace powercrust::internal
