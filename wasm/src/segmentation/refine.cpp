// Cut refinement after ACA, see refine.h.
#include "motionseg/segmentation/refine.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "motionseg/segmentation/linking.h"

namespace motionseg {

void refineCuts(const Eigen::MatrixXd& context, const std::vector<double>& weights, const std::vector<int>& firstFrame,
                double reachFrames, std::vector<Segment>& segments, std::vector<CutEvidence>* evidence,
                const std::vector<int>& fixedCuts) {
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
    const auto fixed = [&](int r) { return std::binary_search(fixedCuts.begin(), fixedCuts.end(), r); };
    if (fixed(cut)) continue;
    const double cutFrame = firstFrame[cut];
    int lo = cut, hi = cut;
    while (lo - 1 > a.start && !fixed(lo) && cutFrame - firstFrame[lo - 1] <= reachFrames) --lo;
    while (hi + 1 < b.end && !fixed(hi) && firstFrame[hi + 1] - cutFrame <= reachFrames) ++hi;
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
      if (cost < bestCost - margin || (cost <= bestCost + margin && std::abs(t - cut) < std::abs(best - cut))) {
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

void placeCutsAtChange(const std::vector<double>& change, const std::vector<int>& firstFrame, double reachFrames,
                       std::vector<Segment>& segments, std::vector<CutEvidence>* evidence,
                       const std::vector<int>& fixedCuts) {
  if (change.size() != firstFrame.size())
    throw std::invalid_argument("placeCutsAtChange: one change value and one first frame per reduced frame");
  for (std::size_t i = 1; i < segments.size(); ++i) {
    Segment& a = segments[i - 1];
    Segment& b = segments[i];
    const int cut = b.start;
    if (a.cluster == b.cluster || std::binary_search(fixedCuts.begin(), fixedCuts.end(), cut)) continue;
    int best = cut;
    for (int r = a.start + 1; r < b.end; ++r) {
      const double distance = std::abs(double(firstFrame[r]) - double(firstFrame[cut]));
      if (distance > reachFrames) continue;
      const auto blocked = std::lower_bound(fixedCuts.begin(), fixedCuts.end(), std::min(r, cut) + 1);
      if (blocked != fixedCuts.end() && *blocked < std::max(r, cut)) continue;  // across a splice
      const bool larger = change[r] > change[best];
      const bool nearer = change[r] == change[best] && std::abs(r - cut) < std::abs(best - cut);
      if (larger || nearer) best = r;
    }
    if (best == cut) continue;
    a.end = b.start = best;
    if (evidence)
      for (CutEvidence& e : *evidence)
        if (e.cut == cut) e.cut = best;
  }
}

void absorbShortBehaviours(const Eigen::MatrixXd& context, const std::vector<double>& weights, double minWeight,
                           std::vector<Segment>& segments, const std::vector<int>& fixedCuts, bool keepEveryCluster) {
  const int n = int(context.cols());
  if (int(weights.size()) != n) throw std::invalid_argument("absorbShortBehaviours: one weight per reduced frame");
  const auto pieceEnd = [&](int r) {
    return r == 0 || r == n || std::binary_search(fixedCuts.begin(), fixedCuts.end(), r);
  };
  const Eigen::MatrixXd mean = clusterMeans(context, weights, segments);
  while (segments.size() > 1) {
    int shortest = -1;
    double shortestWeight = minWeight;
    for (int i = 0; i < int(segments.size()); ++i) {
      const Segment& s = segments[i];
      const double w = segmentWeight(s, weights);
      const bool lastOfItsCluster =
          keepEveryCluster && std::none_of(segments.begin(), segments.end(), [&](const Segment& other) {
            return &other != &s && other.cluster == s.cluster;
          });
      if (w < shortestWeight && !(pieceEnd(s.start) && pieceEnd(s.end)) && !lastOfItsCluster) {
        shortestWeight = w;
        shortest = i;
      }
    }
    if (shortest < 0) return;
    const Segment& s = segments[shortest];
    const bool canGoBack = shortest > 0 && !pieceEnd(s.start);
    const bool canGoOn = shortest + 1 < int(segments.size()) && !pieceEnd(s.end);
    int into = canGoBack ? shortest - 1 : shortest + 1;
    if (canGoBack && canGoOn) {
      Eigen::VectorXd own = Eigen::VectorXd::Zero(context.rows());
      for (int r = s.start; r < s.end; ++r) own += context.col(r) * weights[r];
      own /= shortestWeight;
      const double back = (own - mean.col(segments[shortest - 1].cluster)).squaredNorm();
      const double on = (own - mean.col(segments[shortest + 1].cluster)).squaredNorm();
      into = on < back ? shortest + 1 : shortest - 1;
    }
    segments[shortest].cluster = segments[into].cluster;
    segments = mergeSameClusterRuns(segments);
  }
}

void mergeFixedSuccessions(std::vector<Segment>& segments, const std::vector<int>& fixedCuts, int minRepeats) {
  // A segment that begins at a splice follows nothing within its piece.
  const auto continuesPiece = [&](const Segment& s) {
    return !std::binary_search(fixedCuts.begin(), fixedCuts.end(), s.start);
  };
  constexpr int kNone = -1, kVaries = -2;
  for (bool merged = true; merged && minRepeats >= 1;) {
    merged = false;
    int clusters = 0;
    for (const Segment& s : segments) clusters = std::max(clusters, s.cluster + 1);
    // Per cluster: how many runs it has, the one cluster all of them lead into within their
    // piece and the one all of them come from (kVaries: not always the same, or none).
    std::vector<int> runs(clusters, 0), next(clusters, kNone), previous(clusters, kNone);
    const auto agree = [&](int& seen, int now) { seen = seen == kNone || seen == now ? now : kVaries; };
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const int c = segments[i].cluster;
      ++runs[c];
      agree(next[c], i + 1 < segments.size() && continuesPiece(segments[i + 1]) ? segments[i + 1].cluster : kVaries);
      agree(previous[c], i > 0 && continuesPiece(segments[i]) ? segments[i - 1].cluster : kVaries);
    }
    for (int a = 0; a < clusters && !merged; ++a) {
      const int b = next[a];
      if (runs[a] < minRepeats || b < 0 || previous[b] != a) continue;
      for (Segment& s : segments)
        if (s.cluster == b) s.cluster = a;
      segments = mergeSameClusterRuns(segments);
      merged = true;
    }
  }
}

void decodeByClusters(const Eigen::MatrixXd& space, const std::vector<double>& weights, int halfWindow,
                      double switchSeconds, double rate, std::vector<Segment>& segments,
                      const std::vector<int>& fixedCuts, const std::vector<double>& change) {
  const int n = int(space.cols());
  if (n < 2 || segments.size() < 2 || int(weights.size()) != n) return;
  if (!change.empty() && int(change.size()) != n)
    throw std::invalid_argument("decodeByClusters: one change value per reduced frame");
  const Eigen::MatrixXd scaled = unitVarianceRows(space);
  int k = 0;
  for (const Segment& s : segments) k = std::max(k, s.cluster + 1);
  std::vector<Moments> model(static_cast<std::size_t>(k));
  for (const Segment& s : segments)
    model[std::size_t(s.cluster)].add(momentsOfColumns(scaled, weights, s.start, s.end));
  // misfit[i * k + c]: frame i's window under cluster c, weighted by the frames it stands for.
  std::vector<double> misfit(std::size_t(n) * std::size_t(k));
  for (int i = 0; i < n; ++i) {
    const auto next = std::upper_bound(fixedCuts.begin(), fixedCuts.end(), i);
    const int pieceStart = next == fixedCuts.begin() ? 0 : *(next - 1), pieceEnd = next == fixedCuts.end() ? n : *next;
    const Moments window =
        momentsOfColumns(scaled, weights, std::max(pieceStart, i - halfWindow), std::min(pieceEnd, i + halfWindow + 1));
    for (int c = 0; c < k; ++c) {
      const double d = momentsDistance(window, model[std::size_t(c)]);
      // A cluster with no frames left fits nothing.
      misfit[std::size_t(i) * std::size_t(k) + std::size_t(c)] =
          std::isfinite(d) ? d * d * weights[std::size_t(i)] : std::numeric_limits<double>::max() / 4;
    }
  }
  double own = 0;
  for (const Segment& s : segments)
    for (int i = s.start; i < s.end; ++i) own += misfit[std::size_t(i) * std::size_t(k) + std::size_t(s.cluster)];
  const double switchCost = own / (n / rate) * switchSeconds;
  // Each cut's share of it: the median change over the change at that cut (1 without a profile,
  // or where the take never changes).
  std::vector<double> costScale(std::size_t(n), 1.0);
  if (!change.empty()) {
    std::vector<double> sorted = change;
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    const double median = sorted[std::size_t(n / 2)];
    if (median > 0)
      for (int i = 0; i < n; ++i)
        costScale[std::size_t(i)] =
            change[std::size_t(i)] > 0 ? median / change[std::size_t(i)] : std::numeric_limits<double>::max() / 4;
  }
  std::vector<double> cutCost(static_cast<std::size_t>(n));
  for (int i = 1; i < n; ++i)
    cutCost[std::size_t(i)] =
        std::binary_search(fixedCuts.begin(), fixedCuts.end(), i) ? 0.0 : switchCost * costScale[std::size_t(i)];
  const std::vector<int> state = leastMisfitPath(misfit, k, cutCost);
  std::vector<Segment> decoded;
  for (int i = 0; i < n; ++i) {
    if (!decoded.empty() && decoded.back().cluster == state[std::size_t(i)] &&
        !std::binary_search(fixedCuts.begin(), fixedCuts.end(), i)) {
      decoded.back().end = i + 1;
      continue;
    }
    decoded.push_back({i, i + 1, state[std::size_t(i)]});
  }
  segments = mergeSameClusterRuns(decoded);
  renumberByAppearance(segments);
}

}  // namespace motionseg
