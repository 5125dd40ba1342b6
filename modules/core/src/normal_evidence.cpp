// SPDX-License-Identifier: GPL-3.0-or-later
// Oriented normals as labeling evidence. Fig. 8 labels poles from the
// samples' geometry alone; where a scan is thin or sparse (two sheets a few
// spacings apart, the gap between a statue's feet and its base) it can
// label a ball in the gap inner and join the sheets with a handle. A
// scanner knows from which side it saw each point: its normals settle that
// ball's side directly. They are checked first, because a normal without
// a consistent orientation (estimated from neighbours only) says nothing.
#include "internal/normal_evidence.h"

#include <cstdint>

namespace powercrust::internal {

std::vector<Point> sample_normals(const std::vector<Point>& normals,
                                  const std::vector<Index>& input_to_sample, std::size_t samples) {
  if (normals.empty()) return {};
  std::vector<Point> out(samples, Point::Zero());
  std::vector<std::uint8_t> set(samples, 0);
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const Index s = input_to_sample[i];
    if (s == kNoSample || set[s]) continue;
    set[s] = 1;
    const double length = normals[i].norm();
    if (length > 0 && std::isfinite(length)) out[s] = normals[i] / length;
  }
  return out;
}

NormalCheck check_normals(const std::vector<Point>& samples, const std::vector<Point>& normals,
                          const PoleSet& poles, const std::vector<PoleLabel>& labels,
                          const Options& options) {
  NormalCheck check;
  std::size_t agree = 0;
  for (std::size_t s = 0; s < normals.size(); ++s) {
    if (normals[s].isZero()) continue;
    ++check.samples;
    for (const std::int32_t p : poles.sample_poles[s]) {
      if (p == kNoPole) continue;
      const double c = normal_cosine(normals[s], samples[s], poles.centers[p]);
      if (c == 0) continue;
      ++check.pairs;
      agree += (c < 0) == (labels[p] == PoleLabel::Inner);
    }
  }
  if (check.pairs == 0) return check;
  check.agreement = double(agree) / double(check.pairs);
  if (options.normal_use == Options::NormalUse::Off || !options.settle_labels) return check;
  const double a = options.normal_agreement;
  check.used = options.normal_use == Options::NormalUse::On || check.agreement >= a ||
               check.agreement <= 1 - a;
  check.flipped = options.normal_use == Options::NormalUse::Auto && check.agreement <= 1 - a;
  return check;
}

// A polar ball's four samples are the samples nearest its centre (the ball
// is empty): their normals say on which side of the surface it lies.
NormalVotes pole_normal_votes(const std::vector<Point>& samples, const std::vector<Point>& normals,
                              const PoleSet& poles, const NormalCheck& check) {
  NormalVotes votes;
  if (!check.used) return votes;
  votes.inner.assign(poles.size(), 0.0);
  votes.outer.assign(poles.size(), 0.0);
  for (std::size_t p = 0; p < poles.size(); ++p)
    for (const std::int32_t s : poles.ball_samples[p]) {
      if (s == kNoPole) continue;  // a box corner
      double c = normal_cosine(normals[s], samples[s], poles.centers[p]);
      if (check.flipped) c = -c;
      (c < 0 ? votes.inner : votes.outer)[p] += std::abs(c);
    }
  return votes;
}

}  // namespace powercrust::internal
