// Initial segmentation by the paper's optimised density-peak clustering (Section 6):
// CFSFDP (Rodriguez & Laio 2014) with kNN density (Eq. 2), centre weight rho * delta (Eq. 5),
// the number of clusters from the inflection point of the sorted weights (Eqs. 6-7,
// Algorithm 1; motionseg: the largest gap between consecutive weights), plus the candidates
// after it that a deep valley separates from their nearest denser point
// (CfsfdpOptions::splitValley; not in the paper), and allocation of the other points
// (Algorithm 2); then frame labels become segments (G, E), and the two mirror-image sides of one
// bilateral movement taking turns are merged (mergeMirroredAlternations; not in the paper).
//
// Points are columns of a matrix (here: reduced frames, 0-based). Distances are Euclidean.
// Everything is deterministic: ties in density, distance and weight go to the lower index.
// Memory is O(n * K): no n x n matrix is kept (distances are recomputed row by row).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "motionseg/segmentation/segments.h"

namespace motionseg {

struct CfsfdpOptions {
  int knn = 5;           // K of Eq. 2 and of the allocation
  int clusters = 0;      // 0: from the inflection point; > 0: the `clusters` highest weights
  int maxClusters = 20;  // the inflection point is searched among the first ranks only
  // Linear Eq. 7 ratios below this mean no rank stands out: one cluster (the ratio is
  // undefined for rank 1, so the paper alone could never answer k = 1). See findInflection.
  double singleClusterRatio = 0.5;
  // Min-max normalise each feature row to [0, 1] before measuring distances (FKNN-DPC):
  // exp(-d) in Eq. 2 depends on the scale of d.
  bool normalizeFeatures = true;
  // Allocation. false (default): the original CFSFDP rule, each point takes the label of its
  // nearest denser point (a walk uphill in density). true: FKNN-DPC, labels spread from the
  // centres through kNN links no longer than the mean kNN distance, then the rest by a kNN
  // vote weighted with exp(-d). On motion the kNN graph is a chain through time (consecutive
  // frames are each other's neighbours, transitions included), so spreading leaks from one
  // behaviour into the next; measured on CMU 86_01 with the true k it cost ~0.4 accuracy.
  bool knnAllocation = false;
  // Automatic k only (split test, after Rodriguez & Laio's halo: a border of low density): a
  // candidate ranked AFTER the weights' answer (below maxClusters) whose straight path to its
  // nearest denser point falls below this fraction of its own density, and whose weight is at
  // least splitMinWeight, is a behaviour of its own whatever the weights said, and becomes a
  // centre too; 0: off. Why: the weights alone stop early where several behaviours weigh about
  // the same; two behaviours have sparse space between them, the phases of one a ridge. Without
  // it the HDM05 tuning half falls from 0.85 to 0.72 (docs/pipeline.md).
  double splitValley = 0.68;
  // ... and the weight (Eq. 5, normalised: the top centre has 1) such a candidate needs: below
  // it a deep valley is mostly a side cloud of a behaviour already counted.
  double splitMinWeight = 0.3;
  // The largest gap between consecutive weights (findInflection); false: Eq. 7 on the
  // weights themselves, as published.
  bool largestGap = true;
};

// Intervals of the straight path from a centre to its nearest denser point: its kValleySamples - 1
// inner points are tested (CfsfdpOptions::splitValley). Each costs one O(n)
// pass, so the tests add O(maxClusters * kValleySamples * n) time and no memory beyond O(n * K)
// (the split test only looks at candidates of weight >= splitMinWeight, 0-6 of them here;
// CMU 86_09: cfsfdp ~31 ms, whole pipeline ~0.18 s as before); 20 resolves a valley a
// twentieth of the centre-to-centre distance wide, narrower than any gap between behaviours seen.
constexpr int kValleySamples = 20;

struct CfsfdpResult {
  // Per point, each min-max normalised to [0, 1] (all 0 when constant).
  std::vector<double> rho, delta, weight;
  std::vector<int> nearestHigher;       // nearest point of higher density; -1 for the densest
  std::vector<int> order;               // points by weight, descending
  std::vector<double> sortedWeights;    // weight[order[r]]
  std::vector<double> inflectionRatio;  // what findInflection maximised, per 0-based rank r
                                        // (x = r + 1); 0 where undefined
  int inflection = 1;                   // findInflection's answer: centre candidates are ranks
                                        // [0, inflection)
  std::vector<int> splitRanks;          // ranks >= inflection added by the split test, increasing
  std::vector<int> centers;             // point indices, by rank: the candidates, then the split
                                        // ranks
  std::vector<int> labels;              // cluster per point, 0-based, in rank order of centres
};

// The number of centres x (>= 1) from sorted (descending) weights, searching x in
// [2, maxClusters]: the x where the ratio w_x / w_{x+1} of consecutive weights is largest
// (ranks 1-based as in the paper), i.e. where the sorted weights fall furthest, measured as
// ratios so that a gap counts the same wherever on the curve it lies.
// Why not Eq. 7 (the next drop over the average drop so far): on the linear weights one far
// second peak or one strong first drop sets an average no later gap can beat (it answered 2 or
// 3 on sequences of 8 behaviours); on log weights its ratios have several close maxima on a
// smoothly falling curve, and a small change of features moved the answer between them (CMU
// 86_09: k 4 or 9 from one added feature row). The largest gap is one comparison of the
// curve's own steps. Measured on the development benchmark: CMU 86 and 13 as good or better,
// the HDM05 tuning half as good, and stable under the feature changes tried.
// Weights are floored at kWeightFloor; a drop INTO the floor is not a candidate (when every
// drop is, as on a handful of points, the linear rule's answer is returned).
// 1 when no LINEAR Eq. 7 ratio (the paper's, as published) reaches singleClusterRatio: deep in
// the tail of a single cloud the gaps are noisy, the linear ratios are not. ratios, if given,
// receives log(w_x / w_{x+1}) per 0-based rank (rank x-1 holds it at x; 0 where not evaluated).
// largestGap false: the paper's rule as published, Eq. 7 on the weights themselves: the x in
// [2, maxClusters] of the largest linear ratio (no floor), ratios receiving those; 1 still when
// no ratio reaches singleClusterRatio (0: never).
constexpr double kWeightFloor = 1e-3;
int findInflection(const std::vector<double>& sortedWeights, int maxClusters, double singleClusterRatio,
                   std::vector<double>* ratios = nullptr, bool largestGap = true);

CfsfdpResult cfsfdp(const Eigen::MatrixXd& points, const CfsfdpOptions& options);

// Each row min-max normalised to [0, 1] (CfsfdpOptions::normalizeFeatures). A row whose range
// is at rounding level (a feature that does not change, give or take the last bits of a
// running sum) becomes 0: stretched to [0, 1] its noise would look like structure.
Eigen::MatrixXd normaliseRows(const Eigen::MatrixXd& points);

// Consecutive equal labels become segments (0-based, end exclusive, covering all points);
// cluster ids renumbered 0.. in order of first appearance.
std::vector<Segment> labelsToSegments(const std::vector<int>& labels);

// The two sides of one bilateral movement that take turns quickly are one behaviour: wherever
// three consecutive segments a b a, each of weight at most maxRunWeight, in one piece of
// recording, belong to two clusters whose mean points are mirror images of each other, |m_a - mirror(m_b)| <
// mirrorRatio * |m_a - m_b| (mirror: point row r moves to row mirrorRows[r]), the two clusters
// become one, everywhere; repeated until no such chain is left. Cluster ids are renumbered 0..
// in order of first appearance. Why: a left and a right knee raise are two density peaks, and
// the weights count both, but unlike two behaviours one is the other's mirror image; a behaviour
// between two visits of another (walk, turn, walk) is not. See pipeline.cpp kMirrorRatio.
std::vector<Segment> mergeMirroredAlternations(const std::vector<Segment>& segments, const Eigen::MatrixXd& points,
                                               const std::vector<int>& mirrorRows, const std::vector<double>& weights,
                                               double maxRunWeight, double mirrorRatio,
                                               const std::vector<int>& pieceStarts = {});

}  // namespace motionseg
