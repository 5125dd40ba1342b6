// SPDX-License-Identifier: GPL-3.0-or-later
// Step 4 of §5: the labeling of Fig. 8. Each pole carries beliefs in/out in
// [0, 1]; the most confident unlabeled pole is labeled first and its label
// spreads to the opposite pole of each of its samples (weight -cos of the
// angle p s q) and to the neighbours whose balls it intersects deeply
// (weight -cos alpha). A label, once set, never changes.
#include <algorithm>
#include <cmath>
#include <queue>

#include "internal/label_evidence.h"
#include "internal/labeling.h"

namespace powercrust::internal {
namespace {

// A max-queue with lazy deletion: a pole's older entries are skipped by
// their stamp. Equal priorities pop in pole order, so runs are repeatable.
class BeliefQueue {
 public:
  explicit BeliefQueue(std::size_t n) : stamp_(n, 0) {}
  void push(std::int32_t pole, double priority) { heap_.push({priority, pole, ++stamp_[pole]}); }
  bool pop(std::int32_t& pole) {
    while (!heap_.empty()) {
      const Entry top = heap_.top();
      heap_.pop();
      if (top.stamp == stamp_[top.pole]) {
        pole = top.pole;
        return true;
      }
    }
    return false;
  }

 private:
  struct Entry {
    double priority;
    std::int32_t pole;
    std::uint32_t stamp;
    bool operator<(const Entry& o) const {
      return priority != o.priority ? priority < o.priority : pole > o.pole;
    }
  };
  std::priority_queue<Entry> heap_;
  std::vector<std::uint32_t> stamp_;
};

class Labeler {
 public:
  Labeler(const std::vector<Point>& samples, const PoleSet& poles, const PowerDiagram& pd,
          const DeepNeighbors& deep)
      : samples_(samples), poles_(poles), deep_(deep),
        in_(poles.size(), 0.0), out_(poles.size(), 0.0),
        label_(poles.size(), PoleLabel::Unlabeled), queue_(poles.size()) {
    for (std::size_t p = 0; p < poles.size(); ++p) {
      // Outer for certain: balls reaching the far box corners, and cells on
      // the convex hull (unbounded, so outside any solid).
      if (poles.touches_box[p] || pd.on_hull[p]) out_[p] = 1.0;
      update(static_cast<std::int32_t>(p));
    }
  }

  std::vector<PoleLabel> run(const ProgressCallback& progress) {
    std::size_t done = 0;
    const std::size_t step = std::max<std::size_t>(1, poles_.size() / 20);
    std::int32_t p;
    while (queue_.pop(p)) {
      if (label_[p] != PoleLabel::Unlabeled) continue;
      label_one(p);
      if (progress && ++done % step == 0)
        progress(Phase::Labeling, double(done) / double(poles_.size()));
    }
    return label_;
  }

 private:
  void update(std::int32_t p) {
    const double in = in_[p], out = out_[p];
    queue_.push(p, (in > 0 && out > 0) ? std::abs(in - out) - 1.0 : std::max(in, out));
  }

  std::vector<double>& belief(PoleLabel l) { return l == PoleLabel::Inner ? in_ : out_; }
  static PoleLabel opposite(PoleLabel l) {
    return l == PoleLabel::Inner ? PoleLabel::Outer : PoleLabel::Inner;
  }

  void raise(std::int32_t q, PoleLabel l, double value) {
    if (label_[q] != PoleLabel::Unlabeled) return;
    double& b = belief(l)[q];
    if (value > b) {
      b = value;
      update(q);
    }
  }

  void label_one(std::int32_t p) {
    const PoleLabel l = in_[p] > out_[p] ? PoleLabel::Inner : PoleLabel::Outer;
    const double tmp = l == PoleLabel::Inner ? in_[p] : out_[p];
    label_[p] = l;
    for (Index k = poles_.sample_offsets[p]; k < poles_.sample_offsets[p + 1]; ++k) {
      const Evidence q = opposite_pole(samples_, poles_, p, poles_.samples[k]);
      if (q.pole != kNoPole) raise(q.pole, opposite(l), tmp * q.weight);
    }
    for (std::size_t k = deep_.offsets[p]; k < deep_.offsets[p + 1]; ++k)
      raise(deep_.list[k].pole, l, tmp * deep_.list[k].weight);
  }

  const std::vector<Point>& samples_;
  const PoleSet& poles_;
  const DeepNeighbors& deep_;
  std::vector<double> in_, out_;
  std::vector<PoleLabel> label_;
  BeliefQueue queue_;
};

}  // namespace

std::vector<PoleLabel> label_poles(const std::vector<Point>& samples, const PoleSet& poles,
                                   const PowerDiagram& diagram, const DeepNeighbors& deep,
                                   const ProgressCallback& progress) {
  if (progress) progress(Phase::Labeling, 0.0);
  auto labels = Labeler(samples, poles, diagram, deep).run(progress);
  if (progress) progress(Phase::Labeling, 1.0);
  return labels;
}

}  // namespace powercrust::internal
