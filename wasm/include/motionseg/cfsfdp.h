// Initial segmentation by the paper's optimised density-peak clustering (Section 6):
// CFSFDP (Rodriguez & Laio 2014) with kNN density (Eq. 2), centre weight rho * delta (Eq. 5),
// the number of clusters from the inflection point of the sorted weights (Eqs. 6-7,
// Algorithm 1), less the centres there that are sub-peaks of a denser one (no density valley
// on the way to it, CfsfdpOptions::subPeakValley; not in the paper), plus the candidates after
// it that a deep valley separates from their nearest denser point (CfsfdpOptions::splitValley;
// not in the paper), and allocation of the other points (Algorithm 2); then frame labels
// become segments (G, E), and clusters that are one behaviour taking turns with itself are
// merged (mergeAlternatingClusters, mergeMirroredAlternations; not in the paper).
//
// Points are columns of a matrix (here: reduced frames, 0-based). Distances are Euclidean.
// Everything is deterministic: ties in density, distance and weight go to the lower index.
// Memory is O(n * K): no n x n matrix is kept (distances are recomputed row by row).
#pragma once
#include <Eigen/Core>
#include <vector>

#include "motionseg/pipeline.h"

namespace motionseg {

struct CfsfdpOptions {
  int knn = 5;          // K of Eq. 2 and of the allocation
  int clusters = 0;     // 0: from the inflection point; > 0: the `clusters` highest weights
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
  // Automatic k only (border-density test, after Rodriguez & Laio's halo): a centre of the
  // Eq. 7 answer whose straight path to its nearest denser point never falls below this
  // fraction of its own density (Eq. 2, also at the path's points) is a sub-peak of a denser
  // behaviour and is dropped, its points following their nearest denser point; 0: off.
  // Why: two behaviours are two clouds with sparse space between them (path minimum mostly
  // 0.35-0.70 of the centre's density on CMU 86, Subject 13, HDM05 and synthetic seeds 1-6, a
  // few up to 0.86), while a long or non-stationary behaviour (HDM05 lieDownFloor) gives further
  // peaks on one ridge (0.85-0.95). Sub-peaks with a valley (0.5-0.8) are still kept.
  // Measured: 0.85 takes HDM05 bd_mix2 k 10 -> 8 (accuracy 0.568 -> 0.653), synth seeds 1, 7,
  // 11 k 9/12/12 -> 8/10/10 (+0.04..0.10), nothing else changes (average 0.781 -> 0.791);
  // 0.9 only bd_mix2; 0.8 also bk_mix2 11 -> 10 (average 0.801) but synth seed 2 drops a real
  // behaviour (k 7 -> 6, 0.852 -> 0.720).
  double subPeakValley = 0.85;
  // Automatic k only (split test, the mirror of the sub-peak test): a candidate ranked AFTER
  // the Eq. 7 answer (below maxClusters) whose path to its nearest denser point falls below this
  // fraction of its own density, and whose weight is at least splitMinWeight, is a behaviour of
  // its own whatever Eq. 7 said, and becomes a centre too; 0: off.
  // Why: Eq. 7 stops early where the first weights are close together (synthetic seed 12:
  // w = 1, 0.93, 0.65, ..., so the "average drop so far" at x = 2 is tiny and wins: k 2 of 8).
  // Behaviours Eq. 7 missed had valley ratios 0.38-0.68 at weights 0.32-0.65; further peaks of
  // behaviours already counted 0.64-0.70 at weight >= 0.3, or weigh less (labels used for this
  // diagnosis only). The gap is narrow: 0.65 misses HDM05 bd_mix1's sneak (0.676), 0.72 splits
  // CMU 13_30's squat (0.702, accuracy 0.959 -> 0.880). Measured: real average 0.804 -> 0.827
  // (bd_mix1 k 4 -> 6, 0.664 -> 0.870; nothing else changes); synthetic seeds 1-12 mean 0.730
  // -> 0.816 (seed 12 k 2 -> 6); held-out seeds 13-40 mean 0.665 -> 0.762, correct cuts 166 ->
  // 189 of 252, seeds below 0.6 accuracy 7 -> 1.
  double splitValley = 0.68;
  // ... and the weight (Eq. 5, normalised: the top centre has 1) such a candidate needs: below
  // it a deep valley is mostly a side cloud of a behaviour already counted. Without it 13_30
  // goes to k 6 (0.959 -> 0.914); 0.25 and 0.35 each cost synthetic seed 10 (0.820 -> 0.795,
  // 0.708).
  double splitMinWeight = 0.3;
  // Eq. 7 on log weights (findInflection); false: on the weights themselves, as published.
  bool logInflection = true;
};

// Intervals of the straight path from a centre to its nearest denser point: its kValleySamples - 1
// inner points are tested (CfsfdpOptions::subPeakValley and splitValley). Each costs one O(n)
// pass, so the tests add O(maxClusters * kValleySamples * n) time and no memory beyond O(n * K)
// (the split test only looks at candidates of weight >= splitMinWeight, 0-6 of them here;
// CMU 86_09: cfsfdp ~31 ms, whole pipeline ~0.18 s as before); 20 resolves a valley a
// twentieth of the centre-to-centre distance wide, narrower than any gap between behaviours seen.
constexpr int kValleySamples = 20;

struct CfsfdpResult {
  // Per point, each min-max normalised to [0, 1] (all 0 when constant).
  std::vector<double> rho, delta, weight;
  std::vector<int> nearestHigher;    // nearest point of higher density; -1 for the densest
  std::vector<int> order;            // points by weight, descending
  std::vector<double> sortedWeights;  // weight[order[r]]
  std::vector<double> inflectionRatio;  // Eq. 7 (log scale) per 0-based rank r (x = r + 1); 0 where undefined
  int inflection = 1;                 // Eq. 7's answer: centre candidates are ranks [0, inflection)
  // Per rank of those candidates: lowest density on the path to the nearest denser point over
  // the centre's own density (0 for the densest; empty when the test did not run).
  std::vector<double> valleyRatio;
  std::vector<int> subPeakRanks;      // candidate ranks dropped as sub-peaks, increasing
  std::vector<int> splitRanks;        // ranks >= inflection added by the split test, increasing
  std::vector<int> centers;           // point indices, by rank: the candidates less the sub-peaks,
                                      // then the split ranks
  std::vector<int> labels;            // cluster per point, 0-based, in rank order of centres
};

// Eq. 7 over sorted (descending) weights, on a log scale: the rank x maximising
// k_x^1 / k_1^{x-1} computed on log w (ranks 1-based as in the paper), i.e. where the next
// drop is steepest relative to the average drop so far, drops measured as RATIOS of weights.
// Why logs: with the linear weights of the paper, one far second peak (w_2 close to 1) or one
// strong first drop (w_1 = 1 against w_2 = 0.55) sets an average drop that no later gap can
// beat, so the rule answered 2 or 3 on sequences of 8 behaviours; a ratio of weights is the
// same gap wherever on the curve it lies. Measured on CMU 86, Subject 13 and 12 synthetic
// sequences, it never chose worse than the linear rule and fixed 3 of them.
// Weights are floored at kWeightFloor; a drop INTO the floor is not a candidate (when every
// drop is, as on a handful of points, the linear rule's answer is returned).
// Returns the number of centres x (>= 1), searching x in [2, maxClusters]; 1 when no LINEAR
// Eq. 7 ratio (the paper's, as published) reaches singleClusterRatio: deep in the tail of a
// single cloud the log ratios are noisy, the linear ones are not. When the largest ratio is at
// x = maxClusters (the search cap, not the end of the data), the best x below it is returned:
// the curve was still falling there, so the cap, not a bend, made that rank win. Measured: it
// fires on HDM05 bd_mix2 (k 8 -> 7, accuracy 0.647 -> 0.719) and bk_mix2 (11 -> 10, 0.547 ->
// 0.594) of the 9 real sequences and on 1 of 40 short synthetic ones (k 9 -> 8 of 8); nowhere
// else, so nothing else changes. ratios, if given, receives the log-scale ratio per 0-based
// rank (rank x-1 holds it at x; 0 where not evaluated).
// logScale false: the paper's rule as published, on the weights themselves: the x in
// [2, maxClusters] of the largest linear ratio (no floor, no cap rule), ratios receiving those;
// 1 still when no ratio reaches singleClusterRatio (0: never).
constexpr double kWeightFloor = 1e-3;
int findInflection(const std::vector<double>& sortedWeights, int maxClusters,
                   double singleClusterRatio, std::vector<double>* ratios = nullptr,
                   bool logScale = true);

CfsfdpResult cfsfdp(const Eigen::MatrixXd& points, const CfsfdpOptions& options);

// Each row min-max normalised to [0, 1] (CfsfdpOptions::normalizeFeatures). A row whose range
// is at rounding level (a feature that does not change, give or take the last bits of a
// running sum) becomes 0: stretched to [0, 1] its noise would look like structure.
Eigen::MatrixXd normaliseRows(const Eigen::MatrixXd& points);

// Consecutive equal labels become segments (0-based, end exclusive, covering all points).
// Segments whose weight (sum of `weights` over their points; empty = 1 each) is below
// minWeight are absorbed by a neighbour, shortest first: by the neighbour whose cluster
// mean (in `points`) is nearer to the segment's mean, the earlier one on a tie. Cluster ids
// are then renumbered 0.. in order of first appearance.
std::vector<Segment> labelsToSegments(const std::vector<int>& labels,
                                      const std::vector<double>& weights, double minWeight,
                                      const Eigen::MatrixXd& points);

// Clusters that take turns quickly are one behaviour: wherever at least minRuns consecutive
// segments, each of weight at most maxRunWeight (sum of `weights` over its points; empty = 1
// each), alternate between two clusters (a b a b for 4), those two clusters become one,
// everywhere, and the same-cluster neighbours this creates are joined; repeated until no chain
// is left (minRuns < 2: no change). Cluster ids are renumbered 0.. in order of first appearance.
// Why: a periodic behaviour whose cycle is longer than the context window (left knee raise,
// right knee raise, each ~1.7 s) gives one density peak per half-cycle, and Eq. 7 counts
// both. Distinct behaviours seldom take turns, and when they do (walk, jump, walk, jump) each
// lasts longer than half a cycle; CMU 86 goes back to walking between other behaviours
// (a b a c a). See pipeline.cpp kMinAlternatingRuns and kMaxHalfCycleSeconds.
std::vector<Segment> mergeAlternatingClusters(const std::vector<Segment>& segments, int minRuns,
                                              const std::vector<double>& weights,
                                              double maxRunWeight);

// The two sides of one bilateral movement that take turns quickly are one behaviour: wherever
// three consecutive segments a b a, each of weight at most maxRunWeight, belong to two
// clusters whose mean points are mirror images of each other, |m_a - mirror(m_b)| <
// mirrorRatio * |m_a - m_b| (mirror: point row r moves to row mirrorRows[r]), the two clusters
// become one, everywhere; repeated until no such chain is left. Cluster ids are renumbered 0..
// in order of first appearance. Why: a left and a right knee raise are two density peaks, and
// Eq. 7 counts both, but unlike two behaviours one is the other's mirror image; a behaviour
// between two visits of another (walk, turn, walk) is not. See pipeline.cpp kMirrorRatio.
std::vector<Segment> mergeMirroredAlternations(const std::vector<Segment>& segments,
                                               const Eigen::MatrixXd& points,
                                               const std::vector<int>& mirrorRows,
                                               const std::vector<double>& weights,
                                               double maxRunWeight, double mirrorRatio);

// Long takes: the initial segmentations of consecutive windows of one take, each with its own
// cluster ids, made into one (see pipeline.cpp kLongTakeSeconds for why). Two clusters of
// different windows are one behaviour when their mean points are nearer than linkRatio times
// the mean of their two spreads (a cluster's spread: the weighted RMS distance of its points to
// its mean). Pairs are taken nearest first, and two clusters of one window are never joined:
// that window's own CFSFDP told them apart. Window w's segment [s, e) (its own points, 0-based)
// becomes [s + offset, e + offset) of `points`; the windows must tile the points in order.
// targetClusters > 0 (a forced k) replaces the ratio: pairs are linked nearest first until that
// many groups are left, clusters of one window only once no other pair can be linked (fewer
// clusters in all than the target: as many as there are). Returns segments over all points,
// same-cluster neighbours joined, ids renumbered 0.. in order of first appearance.
// Deterministic (ties: the earlier pair).
struct WindowSegmentation {
  int offset = 0;                 // first point of the window
  std::vector<Segment> segments;  // a partition of the window's points, local cluster ids
};
std::vector<Segment> linkWindows(const std::vector<WindowSegmentation>& windows,
                                 const Eigen::MatrixXd& points, const std::vector<double>& weights,
                                 double linkRatio, int targetClusters = 0);

}  // namespace motionseg
