// Returns to rest, see recurrence.h.
#include "motionseg/segmentation/recurrence.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motionseg/segmentation/change.h"
#include "motionseg/segmentation/features.h"

namespace motionseg {
namespace {
// The stretch a pose is counted in once, and the time either side of a frame where its own pose
// is not a return: about as long as a pose is held between two actions.
constexpr double kStretchSeconds = 1.0;
}  // namespace

std::vector<double> poseRecurrence(const Eigen::MatrixXd& poses, const std::vector<double>& seconds,
                                   double nearQuantile) {
  const int n = int(poses.cols());
  if (int(seconds.size()) != n) throw std::invalid_argument("poseRecurrence: one time per frame");
  if (!(nearQuantile > 0 && nearQuantile <= 1)) throw std::invalid_argument("poseRecurrence: quantile in (0, 1]");
  std::vector<double> recurrence(std::size_t(n), 0.0);
  if (n < 2) return recurrence;
  const int stride = (n + kRecurrenceSamples - 1) / kRecurrenceSamples;
  std::vector<int> sample;
  for (int j = 0; j < n; j += stride) sample.push_back(j);
  const int m = int(sample.size());
  const FrameDistances toSample(poses, sample);

  // The same frames frameDistanceQuantile compares.
  const double near = frameDistanceQuantile(poses, nearQuantile, kRecurrenceSamples);
  std::vector<double> row(static_cast<std::size_t>(m));

  std::vector<long long> stretch(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j)
    stretch[std::size_t(j)] = (long long)std::floor(seconds[std::size_t(sample[j])] / kStretchSeconds);
  double most = 0;
  for (int i = 0; i < n; ++i) {
    toSample.euclideanFrom(poses.col(i).eval().data(), row.data());
    const double t = seconds[std::size_t(i)];
    long long last = 0;
    int count = 0;
    for (int j = 0; j < m; ++j) {
      if (std::abs(seconds[std::size_t(sample[j])] - t) <= kStretchSeconds || !(row[std::size_t(j)] < near)) continue;
      // The sample is in time order, so a stretch's frames come together.
      if (count == 0 || stretch[std::size_t(j)] != last) ++count;
      last = stretch[std::size_t(j)];
    }
    recurrence[std::size_t(i)] = count;
    most = std::max(most, double(count));
  }
  if (most > 0)
    for (double& r : recurrence) r /= most;
  return recurrence;
}

void joinPhasesAwayFromRest(const std::vector<double>& recurrence, const std::vector<double>& seconds,
                            const std::vector<double>& weights, double reachSeconds, double minRecurrence,
                            std::vector<Segment>& segments, const std::vector<int>& fixedCuts,
                            std::vector<int>* joined) {
  const std::size_t n = recurrence.size();
  if (seconds.size() != n || weights.size() != n)
    throw std::invalid_argument("joinPhasesAwayFromRest: one time and weight per frame");
  if (segments.size() < 2) return;
  std::vector<Segment> kept{segments.front()};
  double heaviest = segmentWeight(segments.front(), weights);
  for (std::size_t s = 1; s < segments.size(); ++s) {
    const Segment& next = segments[s];
    const double weight = segmentWeight(next, weights);
    const double cut = seconds[std::size_t(next.start)];
    bool atRest = std::binary_search(fixedCuts.begin(), fixedCuts.end(), next.start);
    for (int i = next.start; !atRest && i >= 0 && cut - seconds[std::size_t(i)] <= reachSeconds; --i)
      atRest = recurrence[std::size_t(i)] >= minRecurrence;
    for (std::size_t i = std::size_t(next.start); !atRest && i < n && seconds[i] - cut <= reachSeconds; ++i)
      atRest = recurrence[i] >= minRecurrence;
    if (atRest) {
      kept.push_back(next);
      heaviest = weight;
      continue;
    }
    if (joined) joined->push_back(next.start);
    // The joined segment is its heaviest part's behaviour.
    kept.back().end = next.end;
    if (weight > heaviest) {
      kept.back().cluster = next.cluster;
      heaviest = weight;
    }
  }
  segments = mergeSameClusterRuns(kept);
}

}  // namespace motionseg
