// Cut refinement after ACA, see refine.h.
#include "motionseg/refine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace motionseg {

void refineCuts(const Eigen::MatrixXd& context, const std::vector<double>& weights,
                const std::vector<int>& firstFrame, double reachFrames,
                std::vector<Segment>& segments, std::vector<CutEvidence>* evidence) {
  const int n = int(context.cols());
  if (int(weights.size()) != n || int(firstFrame.size()) != n)
    throw std::invalid_argument("refineCuts: one weight and one first frame per reduced frame");
  if (!(reachFrames >= 0)) throw std::invalid_argument("refineCuts: reach must be >= 0");
  int expected = 0;
  for (const Segment& s : segments) {
    if (s.start != expected || s.end <= s.start || s.cluster < 0)
      throw std::invalid_argument("refineCuts: segments must partition the reduced frames");
    expected = s.end;
  }
  if (expected != n) throw std::invalid_argument("refineCuts: segments must cover every reduced frame");
  if (evidence) evidence->clear();
  if (segments.size() < 2) return;

  // Cluster means as ACA left them: every cut is judged against the same means.
  const Eigen::MatrixXd mean = clusterMeans(context, weights, segments);

  std::vector<double> gain;  // per frame in the window: cost under a minus cost under b
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    Segment& a = segments[i];
    Segment& b = segments[i + 1];
    if (a.cluster == b.cluster) continue;  // no behaviour change to place
    const int cut = b.start;
    const double cutFrame = firstFrame[cut];
    int lo = cut, hi = cut;
    while (lo - 1 > a.start && cutFrame - firstFrame[lo - 1] <= reachFrames) --lo;
    while (hi + 1 < b.end && firstFrame[hi + 1] - cutFrame <= reachFrames) ++hi;
    if (hi == lo) continue;

    gain.resize(hi - lo);
    CutEvidence seen;
    for (int f = lo; f < hi; ++f) {
      const double toA = (context.col(f) - mean.col(a.cluster)).squaredNorm();
      const double toB = (context.col(f) - mean.col(b.cluster)).squaredNorm();
      gain[f - lo] = weights[f] * (toA - toB);
      if (evidence) {
        seen.toBefore.push_back(toA);
        seen.toAfter.push_back(toB);
      }
    }
    // cost(t) - cost(lo) = sum_{f in [lo, t)} gain_f, swept from t = lo upwards.
    double cost = 0, bestCost = 0;
    int best = lo;
    for (int t = lo + 1; t <= hi; ++t) {
      cost += gain[t - 1 - lo];
      // Differences below rounding level are ties.
      const double margin = 1e-9 * std::max(1.0, std::abs(bestCost));
      if (cost < bestCost - margin ||
          (cost <= bestCost + margin && std::abs(t - cut) < std::abs(best - cut))) {
        bestCost = std::min(cost, bestCost);
        best = t;
      }
    }
    a.end = best;
    b.start = best;
    if (evidence) {
      seen.cut = best;
      seen.aca = cut;
      seen.first = lo;
      evidence->push_back(std::move(seen));
    }
  }
}

}  // namespace motionseg
