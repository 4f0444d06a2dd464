// Linking clusters found in separate parts into one set: the windows of a long take (pipeline.h)
// and the takes of a behaviour library (library.h) alike.
//
// A segment is summarised by the count, mean and variance of its frames' feature columns
// (Moments), in units where each row's variance over everything compared is about 1; a cluster
// by the pooled moments of its segments, a diagonal Gaussian. Two are compared by the RMS, over
// the rows and both ways, of the z-score of one's frames under the other (momentsDistance): 1
// is as far as the frames of a cluster typically are from its own mean.
#pragma once
#include <Eigen/Core>
#include <vector>

namespace motionseg {

struct Moments {
  double count = 0;  // frames (or their weight)
  Eigen::VectorXd mean, variance;
  void add(const Moments& other);  // pooled with other's frames
};

// points with each row divided by its standard deviation over the columns (a row that never
// changes left as it is): the units momentsDistance compares in.
Eigen::MatrixXd unitVarianceRows(Eigen::MatrixXd points);

// The moments of columns [start, end) of points, each column weighted (weights empty: 1 each);
// empty (count 0) when the range holds none.
Moments momentsOfColumns(const Eigen::MatrixXd& points, const std::vector<double>& weights, int start, int end);

// sqrt((mean over rows of (v_a + (m_a - m_b)^2) / (v_b + floor) + the same with a and b
// swapped) / 2), floor = kVarianceFloor: symmetric, 0 for two equal still clusters, infinite
// when either is empty. rowsKept < 1: the mean over that fraction of the rows only, those where
// the two are nearest, so that a few rows cannot decide alone.
double momentsDistance(const Moments& a, const Moments& b, double rowsKept = 1.0);

// The value that best tells the own samples (to be accepted, below it) from the others (to be
// rejected), each side weighted by its samples' weights and the two sides alike: the geometric
// middle of the best gap. With one side only: just beyond the farthest own value, or half the
// nearest other; neither: infinite.
struct SeparationSample {
  double value, weight;
  bool own;
};
double bestSeparation(std::vector<SeparationSample> samples);

// The distance that best tells a segment's distance to its own cluster without it (clusters of
// two segments or more) from its distance to the nearest other cluster of those it is compared
// with (comparedWith[s]: cluster ids), weighted by the segments' counts (bestSeparation).
double separatingThreshold(const std::vector<Moments>& segments, const std::vector<int>& cluster,
                           const std::vector<std::vector<int>>& comparedWith);

// Clusters joined, nearest first, while within the threshold of each other, never two that
// share a part (part: per segment; the joined cluster holds the parts of both). targetClusters
// > 0: joined past the threshold until that many are left, across parts first, then within
// one. Returns each segment's cluster, numbered by first appearance. O(clusters^2) memory, and
// O(clusters^3) time at most.
std::vector<int> linkClusters(const std::vector<Moments>& segments, std::vector<int> cluster,
                              const std::vector<int>& part, double threshold, int targetClusters = 0);

// The clusters of several parts (takes, or a long take's windows) linked into one set: the
// threshold learnt from what the parts' segmentations say (a part's clusters are distinct: each
// segment is compared with the other clusters of its part), then linkClusters. threshold, if
// given, receives the one learnt.
std::vector<int> linkParts(const std::vector<Moments>& segments, const std::vector<int>& cluster,
                           const std::vector<int>& part, int targetClusters = 0, double* threshold = nullptr);

}  // namespace motionseg
