// Density-peak clustering: the number of well-separated blobs, the inflection point of
// Algorithm 1, allocation, determinism, degenerate inputs, and labels -> segments.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>

#include "motionseg/segmentation/cfsfdp.h"

using namespace motionseg;

namespace {

// Own PRNG and Box-Muller: the standard distributions differ between library implementations.
struct Random {
  uint64_t state;
  double uniform() {  // (0, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double((state >> 11) | 1) / 9007199254740992.0);
  }
  double normal() { return std::sqrt(-2 * std::log(uniform())) * std::cos(6.283185307179586 * uniform()); }
};

// `blobs` Gaussian blobs in 2-D (sd 1) on a circle of radius 12, of `perBlob` points each,
// points interleaved so that blob membership is i % blobs.
Eigen::MatrixXd gaussianBlobs(int blobs, int perBlob, uint64_t seed, double spread = 1.0) {
  Random rng{seed};
  Eigen::MatrixXd x(2, blobs * perBlob);
  for (int i = 0; i < x.cols(); ++i) {
    const double angle = 6.283185307179586 * (i % blobs) / blobs;
    x(0, i) = 12 * std::cos(angle) + spread * rng.normal();
    x(1, i) = 12 * std::sin(angle) + spread * rng.normal();
  }
  return x;
}

// Fraction of points whose label is the majority label of their blob, each blob's majority
// label being distinct.
double purity(const std::vector<int>& labels, int blobs) {
  std::vector<std::map<int, int>> counts(blobs);
  for (int i = 0; i < int(labels.size()); ++i) counts[i % blobs][labels[i]]++;
  std::set<int> used;
  int agree = 0;
  for (const auto& c : counts) {
    auto best = c.begin();
    for (auto it = c.begin(); it != c.end(); ++it)
      if (it->second > best->second) best = it;
    if (!used.insert(best->first).second) return 0;  // two blobs share a label
    agree += best->second;
  }
  return double(agree) / labels.size();
}

}  // namespace

TEST(Cfsfdp, FindsTheNumberOfWellSeparatedBlobs) {
  for (int blobs = 3; blobs <= 4; ++blobs) {
    for (uint64_t seed : {1u, 2u, 3u}) {
      const Eigen::MatrixXd x = gaussianBlobs(blobs, 80, seed);
      const CfsfdpResult r = cfsfdp(x, {});
      EXPECT_EQ(r.inflection, blobs) << blobs << " blobs, seed " << seed;
      EXPECT_EQ(int(r.centers.size()), blobs);
      EXPECT_GE(purity(r.labels, blobs), 0.99) << blobs << " blobs, seed " << seed;
      // Every centre sits in a different blob.
      std::set<int> blobOfCentre;
      for (int c : r.centers) blobOfCentre.insert(c % blobs);
      EXPECT_EQ(int(blobOfCentre.size()), blobs);
    }
  }
}

// Five blobs: four on a square around a denser middle one. (Layout matters for Eq. 7: when the
// second-densest peak lies far from the densest, e.g. at the opposite end of a row of blobs,
// its delta is the whole width and w_2 comes close to w_1 = 1, so the ratio at x = 2 is large
// and Algorithm 1 answers 2. That is the paper's criterion, kept as published.)
TEST(Cfsfdp, FindsFiveBlobsAroundADenserMiddle) {
  for (uint64_t seed : {1u, 2u, 3u}) {
    Random rng{seed};
    const double centre[5][2] = {{0, 0}, {12, 12}, {-12, 12}, {-12, -12}, {12, -12}};
    Eigen::MatrixXd x(2, 400);
    std::vector<int> blob(400);
    for (int i = 0; i < 400; ++i) {
      blob[i] = i < 120 ? 0 : 1 + (i - 120) % 4;  // 120 points in the middle, 70 in each corner
      x(0, i) = centre[blob[i]][0] + rng.normal();
      x(1, i) = centre[blob[i]][1] + rng.normal();
    }
    const CfsfdpResult r = cfsfdp(x, {});
    EXPECT_EQ(r.inflection, 5) << "seed " << seed;
    std::set<std::pair<int, int>> pairs;
    for (int i = 0; i < 400; ++i) pairs.insert({blob[i], r.labels[i]});
    EXPECT_EQ(pairs.size(), 5u) << "seed " << seed;  // one label per blob, one blob per label
  }
}

TEST(Cfsfdp, OneBlobIsOneCluster) {
  const CfsfdpResult r = cfsfdp(gaussianBlobs(1, 200, 7), {});
  EXPECT_EQ(r.inflection, 1);
  for (int l : r.labels) EXPECT_EQ(l, 0);
}

TEST(Cfsfdp, DecisionGraphIsNormalisedAndConsistent) {
  const Eigen::MatrixXd x = gaussianBlobs(4, 50, 11);
  const CfsfdpResult r = cfsfdp(x, {});
  const int n = int(x.cols());
  ASSERT_EQ(int(r.rho.size()), n);
  ASSERT_EQ(int(r.sortedWeights.size()), n);
  ASSERT_EQ(int(r.inflectionRatio.size()), n);
  double maxRho = 0, maxDelta = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_GE(r.rho[i], 0);
    EXPECT_LE(r.rho[i], 1);
    EXPECT_GE(r.delta[i], 0);
    EXPECT_LE(r.delta[i], 1);
    EXPECT_DOUBLE_EQ(r.weight[i], r.rho[i] * r.delta[i]);  // Eq. 5
    maxRho = std::max(maxRho, r.rho[i]);
    maxDelta = std::max(maxDelta, r.delta[i]);
    if (i > 0) EXPECT_GE(r.sortedWeights[i - 1], r.sortedWeights[i]);
    EXPECT_EQ(r.weight[r.order[i]], r.sortedWeights[i]);
  }
  EXPECT_EQ(maxRho, 1);
  EXPECT_EQ(maxDelta, 1);
  // The densest point has no denser neighbour and is the first centre.
  EXPECT_EQ(r.nearestHigher[r.centers[0]], -1);
}

TEST(Cfsfdp, InflectionPointOnAHandMadeCurve) {
  // Three clear peaks, then a slow tail: the weights fall furthest, as a ratio, after rank 3
  // (0.8 -> 0.1, x 8; every other step is at most x 1.25).
  std::vector<double> ratios;
  const std::vector<double> w = {1.0, 0.9, 0.8, 0.1, 0.09, 0.08, 0.07, 0.06};
  EXPECT_EQ(findInflection(w, 20, 0.5, &ratios), 3);
  ASSERT_EQ(ratios.size(), w.size());
  EXPECT_EQ(ratios[0], 0);                              // not a candidate: x = 1 is the linear rule's to call
  EXPECT_NEAR(ratios[1], std::log(0.9 / 0.8), 1e-12);   // x = 2
  EXPECT_NEAR(ratios[2], std::log(0.8 / 0.1), 1e-12);   // x = 3
  EXPECT_NEAR(ratios[3], std::log(0.1 / 0.09), 1e-12);  // x = 4
  EXPECT_EQ(ratios.back(), 0);                          // no step after the last rank

  // The same ratio counts the same wherever it lies. A 0.36 -> 0.25 drop after rank 9 is a
  // bigger step (x 0.69) than 0.79 -> 0.6 after rank 3 (x 0.76), but smaller in absolute terms:
  // the paper's linear Eq. 7 (1.81 at x = 3 against 1.38 at x = 9) answers 3, the gap rule 9.
  const std::vector<double> lateGap = {1.0, 0.8, 0.79, 0.6, 0.55, 0.5, 0.45, 0.40, 0.36, 0.25, 0.24, 0.23};
  EXPECT_EQ(findInflection(lateGap, 20, 0.5), 9);
  EXPECT_EQ(findInflection(lateGap, 20, 0, &ratios, false), 3);
  EXPECT_NEAR(ratios[2], (0.79 - 0.6) / ((1.0 - 0.79) / 2), 1e-12);   // x = 3: 1.81
  EXPECT_NEAR(ratios[8], (0.36 - 0.25) / ((1.0 - 0.36) / 8), 1e-12);  // x = 9: 1.38
  // Ranks at the weight floor are not candidates: a drop to an exact 0 is where min-max
  // normalisation put the least dense point, not a gap.
  EXPECT_EQ(findInflection({1.0, 0.9, 0.3, 0.28, 0.26, 0.0, 0.0}, 20, 0.5, &ratios), 2);
  EXPECT_EQ(ratios[4], 0);  // x = 5, the drop to 0, is not evaluated

  // The search stops at maxClusters.
  const std::vector<double> late = {1.0, 0.95, 0.9, 0.85, 0.8, 0.1, 0.05};
  EXPECT_EQ(findInflection(late, 20, 0.5), 5);
  EXPECT_LE(findInflection(late, 4, 0.5), 4);  // only x in [2, 4] is searched
  // One peak: every later drop is shallower than the first: one cluster (the linear rule).
  EXPECT_EQ(findInflection({1.0, 0.1, 0.09, 0.085, 0.08}, 20, 0.5), 1);
  // A flat start then a drop into the floor: the linear rule answers, with finite ratios.
  EXPECT_EQ(findInflection({1.0, 1.0, 0.0, 0.0}, 20, 0.5, &ratios), 2);
  for (double r : ratios) EXPECT_TRUE(std::isfinite(r));
  // A step within a plateau is no step at all.
  EXPECT_EQ(findInflection({1.0, 0.9, 0.9, 0.5}, 20, 0.5, &ratios), 3);
  EXPECT_EQ(ratios[1], 0);
  // Nothing to go on.
  EXPECT_EQ(findInflection({0, 0, 0, 0}, 20, 0.5), 1);
  EXPECT_EQ(findInflection({}, 20, 0.5), 0);
  EXPECT_EQ(findInflection({0.3}, 20, 0.5), 1);
}

// Three blobs of one shape on a line, two far apart and one between, nearer the first: the
// first two weights are close to 1 and the third well below, so the paper's Eq. 7 ("average
// drop so far" tiny at x = 2) answers 2. The third blob is separated from its nearest denser
// point by empty space, so the split test (cfsfdp.h splitValley) makes it a centre too,
// whatever rule counted the others.
TEST(Cfsfdp, ASeparateBlobAfterTheInflectionIsSplitOff) {
  Random rng{11};
  const int perBlob = 60;
  const double cx[3] = {0, 40, 15}, cy[3] = {0, 0, 0};
  Eigen::MatrixXd x(2, 3 * perBlob);
  for (int i = 0; i < perBlob; ++i) {
    const double dx = rng.normal(), dy = rng.normal();
    for (int b = 0; b < 3; ++b) {
      x(0, 3 * i + b) = cx[b] + dx;
      x(1, 3 * i + b) = cy[b] + dy;
    }
  }
  CfsfdpOptions options;
  options.normalizeFeatures = false;
  options.maxClusters = 6;
  options.largestGap = false;
  const CfsfdpResult split = cfsfdp(x, options);
  ASSERT_EQ(split.inflection, 2) << "Eq. 7 should stop at the two far blobs, or the test tests nothing";
  EXPECT_EQ(split.splitRanks, std::vector<int>{2});
  EXPECT_EQ(split.centers.size(), 3u);
  EXPECT_GT(purity(split.labels, 3), 0.99);
  // Off, or a forced count: Eq. 7's answer (or the user's) stands.
  options.splitValley = 0;
  EXPECT_EQ(cfsfdp(x, options).centers.size(), 2u);
  options.splitValley = CfsfdpOptions{}.splitValley;
  options.clusters = 2;
  EXPECT_TRUE(cfsfdp(x, options).splitRanks.empty());
}

TEST(Cfsfdp, ForcedClusterCount) {
  const Eigen::MatrixXd x = gaussianBlobs(3, 60, 5);
  CfsfdpOptions options;
  options.clusters = 5;
  const CfsfdpResult r = cfsfdp(x, options);
  EXPECT_EQ(r.inflection, 5);
  std::set<int> labels(r.labels.begin(), r.labels.end());
  EXPECT_EQ(int(labels.size()), 5);
}

TEST(Cfsfdp, KnnAllocationAlsoSeparatesBlobs) {
  CfsfdpOptions options;
  options.knnAllocation = true;
  const CfsfdpResult r = cfsfdp(gaussianBlobs(4, 80, 9), options);
  EXPECT_EQ(r.inflection, 4);
  EXPECT_GE(purity(r.labels, 4), 0.99);
}

TEST(Cfsfdp, DeterministicWithTiesBrokenByIndex) {
  // Every point duplicated: densities and distances tie everywhere.
  Eigen::MatrixXd base = gaussianBlobs(3, 30, 4);
  Eigen::MatrixXd x(2, 2 * base.cols());
  x << base, base;
  const CfsfdpResult a = cfsfdp(x, {}), b = cfsfdp(x, {});
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.centers, b.centers);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.delta, b.delta);
  EXPECT_EQ(a.inflectionRatio, b.inflectionRatio);
  // Of two identical points the lower index counts as the denser one.
  const int top = a.centers[0];
  EXPECT_LT(top, int(base.cols()));
}

TEST(Cfsfdp, DegenerateInputs) {
  const CfsfdpResult none = cfsfdp(Eigen::MatrixXd(2, 0), {});
  EXPECT_TRUE(none.labels.empty());
  const CfsfdpResult one = cfsfdp(Eigen::MatrixXd::Ones(2, 1), {});
  EXPECT_EQ(one.labels, std::vector<int>{0});
  EXPECT_EQ(one.inflection, 1);
  const CfsfdpResult two = cfsfdp(Eigen::MatrixXd::Random(2, 2), {});
  EXPECT_EQ(two.labels.size(), 2u);
  // All points identical (a motion that never moves): one cluster, nothing NaN.
  const CfsfdpResult same = cfsfdp(Eigen::MatrixXd::Constant(3, 50, 2.5), {});
  EXPECT_EQ(same.inflection, 1);
  for (int i = 0; i < 50; ++i) {
    EXPECT_EQ(same.labels[i], 0);
    EXPECT_TRUE(std::isfinite(same.rho[i]) && std::isfinite(same.delta[i]));
  }
  // More neighbours asked for than there are points.
  CfsfdpOptions many;
  many.knn = 100;
  EXPECT_EQ(cfsfdp(gaussianBlobs(2, 5, 1), many).labels.size(), 10u);
}

TEST(CfsfdpSegments, RunsBecomeSegments) {
  //            0  1  2  3  4  5  6  7  8  9 10 11
  const std::vector<int> labels = {2, 2, 2, 2, 0, 2, 2, 2, 1, 1, 1, 1};
  // Four runs, clusters renumbered by first appearance (2 -> 0, 0 -> 1, 1 -> 2).
  std::vector<Segment> runs = labelsToSegments(labels);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].start, 0);
  EXPECT_EQ(runs[0].end, 4);
  EXPECT_EQ(runs[0].cluster, 0);
  EXPECT_EQ(runs[1].cluster, 1);
  EXPECT_EQ(runs[1].end, 5);
  EXPECT_EQ(runs[2].cluster, 0);
  EXPECT_EQ(runs[3].cluster, 2);
  EXPECT_EQ(runs[3].end, 12);
  EXPECT_TRUE(labelsToSegments({}).empty());
}

TEST(CfsfdpSegments, TurnsAcrossASpliceAreNoEvidence) {
  // Mirror images a b a take turns, but with a splice inside the chain: clips played one after
  // another that happen to alternate are no bilateral movement, and stay apart.
  const std::vector<Segment> visit = {{0, 4, 0}, {4, 8, 1}, {8, 12, 0}};
  Eigen::MatrixXd points(2, 12);
  for (int f = 0; f < 12; ++f) points.col(f) = f >= 4 && f < 8 ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(1, 0);
  EXPECT_EQ(mergeMirroredAlternations(visit, points, {1, 0}, {}, 4, 0.85, {}).size(), 1u);
  EXPECT_EQ(mergeMirroredAlternations(visit, points, {1, 0}, {}, 4, 0.85, {4}).size(), 3u);
}

TEST(CfsfdpSegments, MirroredClustersThatTakeTurnsMerge) {
  // Two rows, "left" and "right", each the other's mirror. Runs a b a c: a leans left (1, 0),
  // b right (0, 1), c is both at once (2, 2) and is its own mirror.
  const std::vector<Segment> runs = {{0, 4, 0}, {4, 8, 1}, {8, 12, 0}, {12, 16, 2}};
  Eigen::MatrixXd points(2, 16);
  for (int f = 0; f < 16; ++f) {
    const int c = f < 4 || (f >= 8 && f < 12) ? 0 : f < 8 ? 1 : 2;
    points.col(f) = c == 0 ? Eigen::Vector2d(1, 0) : c == 1 ? Eigen::Vector2d(0, 1) : Eigen::Vector2d(2, 2);
  }
  const std::vector<int> mirror = {1, 0};
  std::vector<Segment> s = mergeMirroredAlternations(runs, points, mirror, {}, 4, 0.85);
  ASSERT_EQ(s.size(), 2u);  // a b a is one behaviour now
  EXPECT_EQ(s[0].end, 12);
  EXPECT_EQ(s[1].cluster, 1);
  // Not mirror images: b leans nowhere (3, 3), so mirroring it changes nothing.
  for (int f = 4; f < 8; ++f) points.col(f) = Eigen::Vector2d(3, 3);
  EXPECT_EQ(mergeMirroredAlternations(runs, points, mirror, {}, 4, 0.85).size(), 4u);
  // Mirror images, but each side lasts longer than a half-cycle: two behaviours.
  for (int f = 4; f < 8; ++f) points.col(f) = Eigen::Vector2d(0, 1);
  EXPECT_EQ(mergeMirroredAlternations(runs, points, mirror, {}, 3, 0.85).size(), 4u);
  EXPECT_THROW(mergeMirroredAlternations(runs, points, {0}, {}, 4, 0.85), std::invalid_argument);
}
