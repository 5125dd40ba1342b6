// SPDX-License-Identifier: GPL-3.0-or-later
#include <algorithm>
#include <cmath>
#include <string>

#include "powercrust/error.h"
#include "powercrust/options.h"
#include "powercrust/progress.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/info.h>
#endif

namespace powercrust {

unsigned worker_threads(unsigned threads) {
#ifdef CGAL_LINKED_WITH_TBB
  return std::min(threads, unsigned(std::max(1, tbb::info::default_concurrency())));
#else
  return threads;
#endif
}

void validate(const Options& o) {
  if (!(o.box_scale > 1.0) || !std::isfinite(o.box_scale))
    throw Error("box_scale must be a finite number > 1, got " + std::to_string(o.box_scale));
  if (!(o.deep_intersection_cos >= 0.0 && o.deep_intersection_cos < 1.0))
    throw Error("deep_intersection_cos must be in [0, 1), got " +
                std::to_string(o.deep_intersection_cos));
  if (!(o.noise_lambda >= 0.0 && o.noise_lambda < 1.0))
    throw Error("noise lambda must be in [0, 1), got " + std::to_string(o.noise_lambda));
  if (o.sharp_corners && o.noise_lambda <= 0.0)
    throw Error("sharp corners need the noise test: give a lambda > 0");
  if (!(o.hole_factor >= 0.0) || !std::isfinite(o.hole_factor))
    throw Error("hole factor must be a finite number >= 0, got " + std::to_string(o.hole_factor));
  if (!(o.hole_intersection_cos > -1.0 && o.hole_intersection_cos < 1.0))
    throw Error("hole intersection cosine must be in (-1, 1), got " +
                std::to_string(o.hole_intersection_cos));
  if (!std::isfinite(o.offset)) throw Error("offset must be finite");
  if (!(o.simplify_epsilon >= 0.0 && o.simplify_delta >= 0.0) ||
      !std::isfinite(o.simplify_epsilon) || !std::isfinite(o.simplify_delta))
    throw Error("simplification epsilon and delta must be finite numbers >= 0");
  if (o.simplify_delta > 0.0 && o.simplify_epsilon <= 0.0)
    throw Error("simplification delta needs an epsilon > 0");
  if (!(o.pole_thinning >= 0.0 && o.pole_thinning <= 1.0))
    throw Error("pole_thinning must be in [0, 1], got " + std::to_string(o.pole_thinning));
  if (!(o.normal_agreement > 0.5 && o.normal_agreement <= 1.0))
    throw Error("normal agreement must be in (0.5, 1], got " + std::to_string(o.normal_agreement));
  if (!(o.handle_factor >= 0.0) || !std::isfinite(o.handle_factor))
    throw Error("handle factor must be a finite number >= 0, got " + std::to_string(o.handle_factor));
  if (!(o.outlier_factor >= 0.0) || !std::isfinite(o.outlier_factor))
    throw Error("outlier factor must be a finite number >= 0, got " + std::to_string(o.outlier_factor));
  if (o.smoothing_neighbors != 0 && (o.smoothing_neighbors < 6 || o.smoothing_neighbors > 1000))
    throw Error("smoothing needs 6 to 1000 neighbours (0 = off), got " +
                std::to_string(o.smoothing_neighbors));
  if (o.smoothing_neighbors != 0 && (o.smoothing_rounds < 1 || o.smoothing_rounds > 20))
    throw Error("smoothing rounds must be 1 to 20, got " + std::to_string(o.smoothing_rounds));
  if (!(o.min_component_volume >= 0.0 && o.min_component_volume < 1.0))
    throw Error("min_component_volume must be in [0, 1), got " +
                std::to_string(o.min_component_volume));
  if (!(o.weld_tolerance >= 0.0 && o.weld_tolerance <= 1e-3))
    throw Error("weld_tolerance must be in [0, 1e-3], got " + std::to_string(o.weld_tolerance));
}

void enable_noise_handling(Options& o, double lambda) {
  o.noise_auto = false;
  o.noise_lambda = lambda;
  o.outlier_factor = kNoiseOutlierFactor;
  o.smoothing_neighbors = 48;
  o.smoothing_rounds = 2;
}

const char* normal_use_name(Options::NormalUse use) {
  switch (use) {
    case Options::NormalUse::Off: return "off";
    case Options::NormalUse::Auto: return "auto";
    case Options::NormalUse::On: return "on";
  }
  return "?";
}

Options::NormalUse normal_use_from_name(const std::string& name) {
  for (const auto use : {Options::NormalUse::Auto, Options::NormalUse::On, Options::NormalUse::Off})
    if (name == normal_use_name(use)) return use;
  throw Error("'" + name + "' is not auto, on or off");
}

const char* phase_name(Phase phase) {
  switch (phase) {
    case Phase::Preparing: return "preparing samples";
    case Phase::Denoising: return "denoising samples";
    case Phase::Delaunay: return "Delaunay triangulation";
    case Phase::Poles: return "poles";
    case Phase::PowerDiagram: return "power diagram";
    case Phase::Labeling: return "labeling";
    case Phase::Refinement: return "ball refinement";
    case Phase::Crust: return "crust";
    case Phase::PowerShape: return "power shape";
  }
  return "?";
}

}  // namespace powercrust
