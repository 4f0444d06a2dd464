// Cut refinement after ACA, see refine.h.
#include "motionseg/refine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace motionseg {

void refineCuts(const FrameKernel& kernel, const std::vector<double>& weights,
                const std::vector<int>& firstFrame, double reachFrames,
                std::vector<Segment>& segments) {
  const int n = kernel.n;
  if (int(weights.size()) != n || int(firstFrame.size()) != n)
    throw std::invalid_argument("refineCuts: one weight and one first frame per reduced frame");
  if (!(reachFrames >= 0)) throw std::invalid_argument("refineCuts: reach must be >= 0");
  int expected = 0, clusters = 0;
  for (const Segment& s : segments) {
    if (s.start != expected || s.end <= s.start || s.cluster < 0)
      throw std::invalid_argument("refineCuts: segments must partition the reduced frames");
    expected = s.end;
    clusters = std::max(clusters, s.cluster + 1);
  }
  if (expected != n) throw std::invalid_argument("refineCuts: segments must cover every reduced frame");
  if (segments.size() < 2) return;

  // Cluster memberships as ACA left them: every cut is judged against the same means.
  std::vector<int> label(n);
  for (const Segment& s : segments)
    std::fill(label.begin() + s.start, label.begin() + s.end, s.cluster);
  std::vector<double> clusterWeight(clusters, 0.0);
  for (int i = 0; i < n; ++i) clusterWeight[label[i]] += weights[i];

  std::vector<double> toA, toB;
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

    // Weighted similarity of each frame in the window to the two clusters' means.
    const int window = hi - lo;
    toA.assign(window, 0.0);
    toB.assign(window, 0.0);
    for (int f = lo; f < hi; ++f) {
      double sa = 0, sb = 0;
      for (int g = 0; g < n; ++g) {
        if (label[g] == a.cluster)
          sa += weights[g] * kernel(f, g);
        else if (label[g] == b.cluster)
          sb += weights[g] * kernel(f, g);
      }
      toA[f - lo] = weights[f] * sa / clusterWeight[a.cluster];
      toB[f - lo] = weights[f] * sb / clusterWeight[b.cluster];
    }
    // score(t) = sum_{f < t} toA + sum_{f >= t} toB, swept from t = lo upwards.
    double score = 0;
    for (double v : toB) score += v;
    double bestScore = score;
    int best = lo;
    for (int t = lo + 1; t <= hi; ++t) {
      score += toA[t - 1 - lo] - toB[t - 1 - lo];
      // Differences below rounding level are ties: the kernel is float.
      const double margin = 1e-9 * std::max(1.0, std::abs(bestScore));
      if (score > bestScore + margin ||
          (score >= bestScore - margin && std::abs(t - cut) < std::abs(best - cut))) {
        bestScore = std::max(score, bestScore);
        best = t;
      }
    }
    a.end = best;
    b.start = best;
  }
}

}  // namespace motionseg
