// Segment-list helpers shared by the stages (segments.h).
#include "motionseg/segmentation/segments.h"

#include <algorithm>
#include <stdexcept>

namespace motionseg {

std::vector<Segment> mergeSameClusterRuns(const std::vector<Segment>& segments) {
  std::vector<Segment> merged;
  for (const auto& segment : segments) {
    if (!merged.empty() && merged.back().cluster == segment.cluster && merged.back().end == segment.start)
      merged.back().end = segment.end;
    else
      merged.push_back(segment);
  }
  return merged;
}

void renumberByAppearance(std::vector<Segment>& segments) {
  std::vector<int> renumber;
  int next = 0;
  for (Segment& s : segments) {
    if (s.cluster >= int(renumber.size())) renumber.resize(s.cluster + 1, -1);
    if (renumber[s.cluster] < 0) renumber[s.cluster] = next++;
    s.cluster = renumber[s.cluster];
  }
}

std::vector<int> leastMisfitPath(const std::vector<double>& misfit, int k, const std::vector<double>& cutCost) {
  const std::size_t n = cutCost.size(), states = std::size_t(k);
  if (n == 0 || k < 1) return {};
  if (misfit.size() != n * states) throw std::invalid_argument("leastMisfitPath: one misfit per frame and state");
  std::vector<double> total(misfit.begin(), misfit.begin() + k), step(states);
  std::vector<int> from(n * states, 0);
  for (std::size_t i = 1; i < n; ++i) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < states; ++c)
      if (total[c] < total[best]) best = c;
    for (std::size_t c = 0; c < states; ++c) {
      const bool switched = total[best] + cutCost[i] < total[c];
      from[i * states + c] = switched ? int(best) : int(c);
      step[c] = (switched ? total[best] + cutCost[i] : total[c]) + misfit[i * states + c];
    }
    total.swap(step);
  }
  int c = 0;
  for (std::size_t x = 1; x < states; ++x)
    if (total[x] < total[std::size_t(c)]) c = int(x);
  std::vector<int> state(n);
  for (std::size_t i = n; i-- > 0;) {
    state[i] = c;
    c = from[i * states + std::size_t(c)];
  }
  return state;
}

double segmentWeight(const Segment& segment, const std::vector<double>& weights) {
  if (weights.empty()) return double(segment.end - segment.start);
  double w = 0;
  for (int f = segment.start; f < segment.end; ++f) w += weights[f];
  return w;
}

Eigen::MatrixXd clusterMeans(const Eigen::MatrixXd& points, const std::vector<double>& weights,
                             const std::vector<Segment>& segments) {
  int clusters = 0;
  for (const Segment& s : segments) clusters = std::max(clusters, s.cluster + 1);
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(points.rows(), clusters);
  std::vector<double> clusterWeight(clusters, 0.0);
  for (const Segment& s : segments)
    for (int f = s.start; f < s.end; ++f) {
      const double w = weights.empty() ? 1.0 : weights[f];
      mean.col(s.cluster) += w * points.col(f);
      clusterWeight[s.cluster] += w;
    }
  for (int c = 0; c < clusters; ++c)
    if (clusterWeight[c] > 0) mean.col(c) /= clusterWeight[c];
  return mean;
}

bool tilesFrames(const std::vector<Segment>& segments, int frames, std::string* why) {
  int next = 0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    if (s.start != next || s.end <= s.start || s.cluster < 0) {
      if (why)
        *why = "segment " + std::to_string(i) + " [" + std::to_string(s.start) + ", " + std::to_string(s.end) +
               (s.cluster < 0 ? ") has a negative cluster"
                              : ") does not continue the previous one at frame " + std::to_string(next));
      return false;
    }
    next = s.end;
  }
  if (next != frames) {
    if (why) *why = "segments end at frame " + std::to_string(next) + ", expected " + std::to_string(frames);
    return false;
  }
  return true;
}

}  // namespace motionseg
