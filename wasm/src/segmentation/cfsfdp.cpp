// Optimised density-peak clustering and the initial segmentation (paper Section 6), see cfsfdp.h.
#include "motionseg/segmentation/cfsfdp.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "model/fixed_order_math.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {
namespace {

struct Neighbour {
  double distance;
  int index;
  bool operator<(const Neighbour& o) const {
    return distance < o.distance || (distance == o.distance && index < o.index);
  }
};

// Min-max normalisation to [0, 1] of a vector; a constant vector becomes all 0.
void normaliseUnit(std::vector<double>& v) {
  if (v.empty()) return;
  auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  const double min = *lo, range = *hi - *lo;
  for (double& x : v) x = range > 0 ? (x - min) / range : 0.0;
}

}  // namespace

Eigen::MatrixXd normaliseRows(const Eigen::MatrixXd& points) {
  Eigen::MatrixXd out = points;
  if (out.cols() == 0) return out;
  for (Eigen::Index r = 0; r < out.rows(); ++r) {
    const double lo = out.row(r).minCoeff(), hi = out.row(r).maxCoeff();
    if (hi - lo > 1e-9 * std::max({1.0, std::abs(lo), std::abs(hi)}))
      out.row(r) = (out.row(r).array() - lo) / (hi - lo);
    else
      out.row(r).setZero();
  }
  return out;
}

int findInflection(const std::vector<double>& sortedWeights, int maxClusters, double singleClusterRatio,
                   std::vector<double>* ratios, bool largestGap) {
  const int n = int(sortedWeights.size());
  if (ratios) ratios->assign(n, 0.0);
  if (n <= 2) return std::min(n, 1);
  const double* w = sortedWeights.data();  // w[r] is the paper's w_{r+1}
  const double tiny = 1e-12;
  const double cap = 1e6;  // a drop after an exactly flat start: "infinitely" clear
  // Eq. 7 proper: the next drop over the average drop so far (both as positive numbers).
  auto eq7 = [&](double next, double average) {
    if (average < tiny) return next > tiny ? cap : 0.0;
    return std::min(cap, next / average);
  };
  int best = 1, bestLinear = 1;
  double bestGap = -1, bestLinearRatio = -1;
  const int last = std::min(maxClusters, n - 1);
  for (int x = 2; x <= last; ++x) {
    const double linear = eq7(w[x - 1] - w[x], (w[0] - w[x - 1]) / (x - 1));
    if (linear > bestLinearRatio) {
      bestLinearRatio = linear;
      bestLinear = x;
    }
    if (!largestGap) {
      if (ratios) (*ratios)[x - 1] = linear;
      continue;
    }
    // A drop to (or within) the floor is where min-max normalisation put the least dense or
    // least isolated point, not a gap between behaviours.
    if (w[x] <= kWeightFloor) continue;
    const double gap = detail::fixedLog(w[x - 1] / w[x]);
    if (ratios) (*ratios)[x - 1] = gap;
    if (gap > bestGap) {
      bestGap = gap;
      best = x;
    }
  }
  // Whether there is more than one cluster at all is the linear rule's call: on one blob the
  // tail of small weights has gaps as large as any, while the linear ratios stay low; with two
  // or more behaviours both see a clear drop.
  if (bestLinearRatio < singleClusterRatio) return 1;
  if (!largestGap) return bestLinear;
  // Every candidate drop was into the floor (tiny inputs): only the linear rule can tell.
  return bestGap < 0 ? bestLinear : best;
}

namespace {

// Each point's K nearest others (a row of distances at a time: O(n K) memory) and its density
// rho, Eq. 2.
std::vector<Neighbour> nearestNeighbours(const Eigen::MatrixXd& points, int K, std::vector<double>& rho) {
  const int n = int(points.cols());
  const FrameDistances distances(points);
  std::vector<double> fromFrame(n);
  std::vector<Neighbour> knn(std::size_t(n) * K);
  std::vector<Neighbour> row(n > 1 ? n - 1 : 0);
  rho.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    distances.euclidean(i, 0, n, fromFrame.data());
    int m = 0;
    for (int j = 0; j < n; ++j)
      if (j != i) row[m++] = {fromFrame[j], j};
    std::partial_sort(row.begin(), row.begin() + K, row.end());
    for (int k = 0; k < K; ++k) {
      knn[std::size_t(i) * K + k] = row[k];
      rho[i] += detail::fixedExp(-row[k].distance);
    }
  }
  return knn;
}

// Eqs. 3-4: each point's distance to its nearest denser point (and which it is); the densest
// gets its largest distance. byDensity: the points, densest first.
void nearestDenser(const Eigen::MatrixXd& points, const std::vector<int>& byDensity, CfsfdpResult& out) {
  const int n = int(points.cols());
  // The points in density order, so that the denser points of each are one run [0, rank).
  const FrameDistances denser(points, byDensity);
  std::vector<double> fromFrame(n);
  out.delta.assign(n, 0.0);
  out.nearestHigher.assign(n, -1);
  for (int rank = 1; rank < n; ++rank) {
    const int i = byDensity[rank];
    denser.euclidean(rank, 0, rank, fromFrame.data());
    double best = std::numeric_limits<double>::infinity();
    int bestIndex = -1;
    for (int r = 0; r < rank; ++r) {
      const int j = byDensity[r];
      const double d = fromFrame[r];
      if (d < best || (d == best && j < bestIndex)) {
        best = d;
        bestIndex = j;
      }
    }
    out.delta[i] = best;
    out.nearestHigher[i] = bestIndex;
  }
  const int top = byDensity[0];
  FrameDistances(points).euclidean(top, 0, n, fromFrame.data());
  double farthest = 0;
  for (int j = 0; j < n; ++j) farthest = std::max(farthest, fromFrame[j]);
  out.delta[top] = farthest;
}

// Eq. 5 on the normalised decision graph, and the points by weight.
void decisionWeights(CfsfdpResult& out) {
  const int n = int(out.rho.size());
  normaliseUnit(out.rho);
  normaliseUnit(out.delta);
  out.weight.resize(n);
  for (int i = 0; i < n; ++i) out.weight[i] = out.rho[i] * out.delta[i];
  if (n == 1) out.weight[0] = 1;
  out.order.resize(n);
  std::iota(out.order.begin(), out.order.end(), 0);
  std::stable_sort(out.order.begin(), out.order.end(), [&](int a, int b) { return out.weight[a] > out.weight[b]; });
  out.sortedWeights.resize(n);
  for (int r = 0; r < n; ++r) out.sortedWeights[r] = out.weight[out.order[r]];
}

// The lowest density (Eq. 2, at points that are not frames too) on the straight path from point
// c to its nearest denser point, over c's own density; 0 for the densest point.
double valleyRatio(const Eigen::MatrixXd& points, const std::vector<Neighbour>& knn, int K, int c, int denser) {
  if (denser < 0 || K == 0) return 0.0;
  const int n = int(points.cols());
  std::vector<double> nearest(K);
  auto densityAt = [&](const Eigen::VectorXd& q) {
    std::fill(nearest.begin(), nearest.end(), std::numeric_limits<double>::infinity());
    for (int j = 0; j < n; ++j) {
      const double d = (points.col(j) - q).norm();
      if (d < nearest.back()) {
        nearest.back() = d;
        for (int k = K - 1; k > 0 && nearest[k] < nearest[k - 1]; --k) std::swap(nearest[k], nearest[k - 1]);
      }
    }
    double rho = 0;
    for (int k = 0; k < K; ++k) rho += detail::fixedExp(-nearest[k]);
    return rho;
  };
  double own = 0;
  for (int k = 0; k < K; ++k) own += detail::fixedExp(-knn[std::size_t(c) * K + k].distance);
  double lowest = std::numeric_limits<double>::infinity();
  for (int s = 1; s < kValleySamples; ++s) {
    const double t = double(s) / kValleySamples;
    lowest = std::min(lowest, densityAt((1 - t) * points.col(c) + t * points.col(denser)));
  }
  return own > 0 ? lowest / own : 0.0;
}

// Split test: a candidate ranked after the weights' answer that is separated from its nearest
// denser point by a deep valley (CfsfdpOptions::splitValley) and whose weight is not negligible
// (CfsfdpOptions::splitMinWeight) is a behaviour of its own whatever the weights said, and
// becomes a centre too. Weights are sorted, so the scan stops at the first weight below the
// floor; ranks stay below maxClusters as for the count.
void splitOffCentres(const Eigen::MatrixXd& points, const std::vector<Neighbour>& knn, int K,
                     const CfsfdpOptions& options, CfsfdpResult& out) {
  const int last = std::min(int(points.cols()), options.maxClusters);
  for (int r = out.inflection; r < last && out.sortedWeights[r] >= options.splitMinWeight; ++r) {
    const int c = out.order[r];
    if (out.nearestHigher[c] >= 0 && valleyRatio(points, knn, K, c, out.nearestHigher[c]) < options.splitValley) {
      out.centers.push_back(c);
      out.splitRanks.push_back(r);
    }
  }
}

// Algorithm 2: every point's cluster, from the centres.
void allocate(const std::vector<Neighbour>& knn, int K, const std::vector<int>& byDensity, const CfsfdpOptions& options,
              CfsfdpResult& out) {
  const int n = int(byDensity.size());
  // Allocation (see CfsfdpOptions::knnAllocation). With the FKNN-DPC option: (a) labels
  // spread from the centres through kNN links no longer than the mean kNN distance, so they
  // flow along dense regions and stop at gaps; (b) a kNN vote. (c), for whatever is left (by
  // default everything but the centres), is the original nearest-denser rule.
  out.labels.assign(n, -1);
  std::deque<int> queue;
  for (int c = 0; c < int(out.centers.size()); ++c) {
    out.labels[out.centers[c]] = c;
    queue.push_back(out.centers[c]);
  }
  double meanKnn = 0;
  for (const Neighbour& nb : knn) meanKnn += nb.distance;
  if (!knn.empty()) meanKnn /= double(knn.size());
  if (!options.knnAllocation) queue.clear();
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    for (int k = 0; k < K; ++k) {
      const Neighbour& nb = knn[std::size_t(i) * K + k];
      if (out.labels[nb.index] < 0 && nb.distance <= meanKnn) {
        out.labels[nb.index] = out.labels[i];
        queue.push_back(nb.index);
      }
    }
  }
  // (b) The rest by kNN vote weighted with exp(-d), repeated while it assigns anything.
  const int clusters = int(out.centers.size());
  std::vector<double> votes(clusters);
  for (bool changed = options.knnAllocation; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (out.labels[i] >= 0) continue;
      std::fill(votes.begin(), votes.end(), 0.0);
      bool any = false;
      for (int k = 0; k < K; ++k) {
        const Neighbour& nb = knn[std::size_t(i) * K + k];
        if (out.labels[nb.index] >= 0) {
          votes[out.labels[nb.index]] += detail::fixedExp(-nb.distance);
          any = true;
        }
      }
      if (!any) continue;
      out.labels[i] = int(std::max_element(votes.begin(), votes.end()) - votes.begin());
      changed = true;
    }
  }
  // (c) The label of the nearest denser point, in density order so that one is already
  // labelled (the densest point is a centre).
  for (int rank = 0; rank < n; ++rank) {
    const int i = byDensity[rank];
    if (out.labels[i] < 0) out.labels[i] = out.nearestHigher[i] >= 0 ? out.labels[out.nearestHigher[i]] : 0;
  }
}

}  // namespace

CfsfdpResult cfsfdp(const Eigen::MatrixXd& input, const CfsfdpOptions& options) {
  const int n = int(input.cols());
  CfsfdpResult out;
  if (n == 0) {
    out.inflection = 0;
    return out;
  }
  const Eigen::MatrixXd points = options.normalizeFeatures ? normaliseRows(input) : input;
  const int K = std::max(0, std::min(options.knn, n - 1));
  const std::vector<Neighbour> knn = nearestNeighbours(points, K, out.rho);
  // Density order: higher rho first, lower index on ties, so "denser than" is a strict order.
  std::vector<int> byDensity(n);
  std::iota(byDensity.begin(), byDensity.end(), 0);
  std::stable_sort(byDensity.begin(), byDensity.end(), [&](int a, int b) { return out.rho[a] > out.rho[b]; });
  nearestDenser(points, byDensity, out);
  decisionWeights(out);
  // Algorithm 1 (or the forced count).
  const int found = findInflection(out.sortedWeights, options.maxClusters, options.singleClusterRatio,
                                   &out.inflectionRatio, options.largestGap);
  out.inflection = options.clusters > 0 ? std::min(options.clusters, n) : found;
  out.centers.assign(out.order.begin(), out.order.begin() + out.inflection);
  if (options.clusters == 0 && options.splitValley > 0 && K > 0) splitOffCentres(points, knn, K, options, out);
  // The densest point must lead a cluster, or the fallback below could not reach every point.
  // It always has rho = delta = 1, hence rank 0, unless weights are all equal; make sure.
  if (std::find(out.centers.begin(), out.centers.end(), byDensity[0]) == out.centers.end())
    out.centers.back() = byDensity[0];
  allocate(knn, K, byDensity, options, out);
  return out;
}

std::vector<Segment> labelsToSegments(const std::vector<int>& labels) {
  const int n = int(labels.size());
  std::vector<Segment> runs;
  for (int i = 0; i < n;) {
    int e = i + 1;
    while (e < n && labels[e] == labels[i]) ++e;
    runs.push_back({i, e, labels[i]});
    i = e;
  }
  renumberByAppearance(runs);
  return runs;
}

namespace {

// Whether points [start, end) are one piece of recording: no piece starts inside them.
bool withinOnePiece(const std::vector<int>& pieceStarts, int start, int end) {
  const auto next = std::upper_bound(pieceStarts.begin(), pieceStarts.end(), start);
  return next == pieceStarts.end() || *next >= end;
}

// Clusters a and b become one, under the smaller id, in every segment.
void joinClusters(std::vector<Segment>& runs, int a, int b) {
  const int keep = std::min(a, b), drop = std::max(a, b);
  for (Segment& s : runs)
    if (s.cluster == drop) s.cluster = keep;
}

}  // namespace

std::vector<Segment> mergeMirroredAlternations(const std::vector<Segment>& segments, const Eigen::MatrixXd& points,
                                               const std::vector<int>& mirrorRows, const std::vector<double>& weights,
                                               double maxRunWeight, double mirrorRatio,
                                               const std::vector<int>& pieceStarts) {
  if (int(mirrorRows.size()) != points.rows())
    throw std::invalid_argument("mergeMirroredAlternations: one mirror row per point row");
  std::vector<Segment> runs = segments;
  auto shortRun = [&](const Segment& s) { return segmentWeight(s, weights) <= maxRunWeight; };
  for (bool merged = true; merged && mirrorRatio > 0;) {
    merged = false;
    const Eigen::MatrixXd mean = clusterMeans(points, weights, runs);
    for (std::size_t i = 0; i + 2 < runs.size() && !merged; ++i) {
      const Segment &a = runs[i], &b = runs[i + 1], &c = runs[i + 2];
      if (c.cluster != a.cluster || !shortRun(a) || !shortRun(b) || !shortRun(c) ||
          !withinOnePiece(pieceStarts, a.start, c.end))
        continue;
      Eigen::VectorXd mirrored(points.rows());
      for (Eigen::Index r = 0; r < points.rows(); ++r) mirrored[mirrorRows[r]] = mean(r, b.cluster);
      const double direct = (mean.col(a.cluster) - mean.col(b.cluster)).norm();
      if ((mean.col(a.cluster) - mirrored).norm() < mirrorRatio * direct) {
        joinClusters(runs, a.cluster, b.cluster);
        merged = true;
      }
    }
    if (merged) runs = mergeSameClusterRuns(runs);
  }
  renumberByAppearance(runs);
  return runs;
}

}  // namespace motionseg
