// SPDX-License-Identifier: GPL-3.0-or-later
// Label settling. Fig. 8 labels a pole once, from the strongest belief it
// holds when it reaches the top of the queue, and keeps poles with beliefs
// both ways for last. So a pole with one weak vote (its sample's two poles
// 100 degrees apart: weight 0.2) is labeled before its confused neighbours,
// whose deep intersections would have outvoted it, and never hears of them.
// Where two sheets come close (the edges of two plates a few spacings
// apart, the folds of a noisy scan) such a pole joins the sheets or opens a
// tunnel. Settled, every pole sums the weights of §5.2 under the final
// labels: its deeply intersecting neighbours vote for their label, its
// samples' opposite poles for the other, and, when normals are given, the
// four samples on its ball for the side their normals put it on; the
// smaller sum loses. The first
// sweep visits every pole, later ones the neighbours of flipped poles.
#include <algorithm>

#include "internal/label_settling.h"

namespace powercrust::internal {
namespace {

class Settler {
 public:
  Settler(const std::vector<Point>& samples, const PoleSet& poles, const PowerDiagram& pd,
          const DeepNeighbors& deep, const NormalVotes& normal_votes,
          std::vector<PoleLabel>& labels)
      : samples_(samples), poles_(poles), pd_(pd), deep_(deep), normal_votes_(normal_votes),
        labels_(labels) {}

  void run() {
    std::vector<std::int32_t> work(poles_.size());
    for (std::size_t p = 0; p < work.size(); ++p) work[p] = static_cast<std::int32_t>(p);
    for (int round = 0; !work.empty() && round < kRounds; ++round) {
      std::vector<std::int32_t> next;
      for (const std::int32_t p : work)
        if (outvoted(p)) flip(p, next);
      std::sort(next.begin(), next.end());
      next.erase(std::unique(next.begin(), next.end()), next.end());
      work.swap(next);
    }
  }

 private:
  // The weights are symmetric (a deep intersection, or the angle at a
  // sample, weighs the same from either pole), so every flip lowers the
  // total weight of the pairs that disagree and settling ends; the cap is
  // a guard only (measured: the Happy Buddha's scans settle in 11 sweeps,
  // Berger daratech in 19).
  static constexpr int kRounds = 1000;

  bool inner(std::int32_t q) const { return labels_[q] == PoleLabel::Inner; }

  bool outvoted(std::int32_t p) const {
    if (poles_.touches_box[p] || pd_.on_hull[p]) return false;
    double same = 0, other = 0;
    for (std::size_t k = deep_.offsets[p]; k < deep_.offsets[p + 1]; ++k)
      (inner(deep_.list[k].pole) == inner(p) ? same : other) += deep_.list[k].weight;
    for (Index k = poles_.sample_offsets[p]; k < poles_.sample_offsets[p + 1]; ++k) {
      const Evidence q = opposite_pole(samples_, poles_, p, poles_.samples[k]);
      if (q.pole != kNoPole) (inner(q.pole) != inner(p) ? same : other) += q.weight;
    }
    if (!normal_votes_.empty()) {
      same += (inner(p) ? normal_votes_.inner : normal_votes_.outer)[p];
      other += (inner(p) ? normal_votes_.outer : normal_votes_.inner)[p];
    }
    return other > same;
  }

  void flip(std::int32_t p, std::vector<std::int32_t>& next) {
    labels_[p] = inner(p) ? PoleLabel::Outer : PoleLabel::Inner;
    for (std::size_t k = deep_.offsets[p]; k < deep_.offsets[p + 1]; ++k)
      next.push_back(deep_.list[k].pole);
    for (Index k = poles_.sample_offsets[p]; k < poles_.sample_offsets[p + 1]; ++k) {
      const Evidence q = opposite_pole(samples_, poles_, p, poles_.samples[k]);
      if (q.pole != kNoPole) next.push_back(q.pole);
    }
  }

  const std::vector<Point>& samples_;
  const PoleSet& poles_;
  const PowerDiagram& pd_;
  const DeepNeighbors& deep_;
  const NormalVotes& normal_votes_;
  std::vector<PoleLabel>& labels_;
};

}  // namespace

void settle_labels(const std::vector<Point>& samples, const PoleSet& poles,
                   const PowerDiagram& diagram, const DeepNeighbors& deep,
                   const NormalVotes& normal_votes, std::vector<PoleLabel>& labels) {
  Settler(samples, poles, diagram, deep, normal_votes, labels).run();
}

}  // namespace powercrust::internal
