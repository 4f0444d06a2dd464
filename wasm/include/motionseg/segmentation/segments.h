// Segments: a behaviour's stretch of frames and its cluster, and the helpers the stages share.
// Frames are whatever the caller's are (original frames in results, reduced frames inside the
// pipeline), 0-based, end exclusive.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace motionseg {

struct Segment {
  int start = 0;    // first frame, 0-based
  int end = 0;      // one past the last frame
  int cluster = 0;  // 0-based cluster id
};

// Neighbouring segments of one cluster joined (the behaviours the user sees).
std::vector<Segment> mergeSameClusterRuns(const std::vector<Segment>& segments);

// Cluster ids renumbered 0, 1, ... in order of first appearance.
void renumberByAppearance(std::vector<Segment>& segments);

// Sum of `weights` over the segment's frames; empty weights count 1 per frame.
double segmentWeight(const Segment& segment, const std::vector<double>& weights);

// Column c: the weighted mean of the columns of `points` in cluster c's segments (0 for a
// cluster with no weight); one column per cluster id up to the largest. Empty weights: 1 each.
Eigen::MatrixXd clusterMeans(const Eigen::MatrixXd& points, const std::vector<double>& weights,
                             const std::vector<Segment>& segments);

// The state of each of n frames on the path of least total misfit through k states, plus
// cutCost[i] for every change of state just before frame i (Viterbi). misfit[i * k + c]: frame
// i under state c; cutCost: n values (cutCost[0] unused). Ties keep the state, then take the
// lowest state.
std::vector<int> leastMisfitPath(const std::vector<double>& misfit, int k, const std::vector<double>& cutCost);

// Whether segments tile [0, frames) in order, each non-empty with a cluster id >= 0; if not and
// why is given, it receives what is wrong ("segment 2 [10, 8) does not continue ...").
bool tilesFrames(const std::vector<Segment>& segments, int frames, std::string* why = nullptr);

}  // namespace motionseg
