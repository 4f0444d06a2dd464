// Timing reduction (paper Section 4), see reduction.h.
#include "motionseg/segmentation/reduction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "motionseg/segmentation/features.h"

namespace motionseg {

int automaticDownsample(double fps) {
  // Clamped before the conversion: a huge rate (1 / a tiny BVH Frame Time) overflowed int, and
  // (frames + step - 1) in reduceTiming too, leaving no reduced frames and no segments.
  constexpr double kMaxStep = 1e6;  // far beyond any real rate / 30; keeps frames + step in int
  return fps > 0 && std::isfinite(fps) ? std::max(1, int(std::lround(std::min(fps / 30.0, kMaxStep)))) : 1;
}

double automaticMergeThreshold(const Eigen::MatrixXd& blockFeatures) {
  const int n = int(blockFeatures.cols());
  std::vector<double> steps;
  steps.reserve(n > 1 ? n - 1 : 0);
  for (int i = 0; i + 1 < n; ++i) {
    const double d = frameDistance(blockFeatures, i, i + 1);
    if (d > 0) steps.push_back(d);
  }
  if (steps.empty()) return 0;
  auto mid = steps.begin() + (steps.size() - 1) / 2;
  std::nth_element(steps.begin(), mid, steps.end());
  return 0.25 * *mid;
}

TimingReduction reduceTiming(const Eigen::MatrixXd& features, double fps, const ReductionOptions& options,
                             const std::vector<int>& breaks) {
  if (options.downsample < 0) throw std::invalid_argument("downsample must be >= 0");
  if (options.maxRun < 1) throw std::invalid_argument("maxRun must be >= 1");
  const int frames = int(features.cols());
  TimingReduction out;
  out.step = options.downsample > 0 ? options.downsample : automaticDownsample(fps);
  if (frames == 0) {
    out.features.resize(features.rows(), 0);
    return out;
  }

  // 1. Blocks of `step` frames, each the mean of its frames; the block before a break, and the
  // last one, may be shorter.
  std::vector<int> blockStart;
  std::vector<char> blockBreaks;  // the block begins at a break: no run reaches back across it
  auto nextBreak = breaks.begin();
  for (int first = 0; first < frames;) {
    while (nextBreak != breaks.end() && *nextBreak <= first) ++nextBreak;
    blockStart.push_back(first);
    blockBreaks.push_back(first > 0 && std::binary_search(breaks.begin(), breaks.end(), first));
    first = std::min({frames, first + out.step, nextBreak != breaks.end() ? *nextBreak : frames});
  }
  const int blocks = int(blockStart.size());
  Eigen::MatrixXd blockFeatures(features.rows(), blocks);
  std::vector<double> blockWeight(blocks);
  for (int b = 0; b < blocks; ++b) {
    const int first = blockStart[b], last = b + 1 < blocks ? blockStart[b + 1] : frames;
    blockWeight[b] = last - first;
    blockFeatures.col(b) = features.middleCols(first, last - first).rowwise().mean();
  }

  // 2. Runs of near-identical blocks. Comparing with the run's FIRST block (not the previous
  // one) stops a slow drift from being swallowed into one long run.
  out.mergeThreshold = options.mergeThreshold < 0 ? automaticMergeThreshold(blockFeatures) : options.mergeThreshold;
  std::vector<int> runStart;
  runStart.reserve(blocks);
  for (int b = 0; b < blocks;) {
    int e = b + 1;
    while (e < blocks && e - b < options.maxRun && !blockBreaks[e] &&
           frameDistance(blockFeatures, b, e) < out.mergeThreshold)
      ++e;
    runStart.push_back(b);
    b = e;
  }

  const int reduced = int(runStart.size());
  out.start.resize(reduced);
  out.weight.resize(reduced);
  out.features.resize(features.rows(), reduced);
  for (int r = 0; r < reduced; ++r) {
    const int b0 = runStart[r], b1 = r + 1 < reduced ? runStart[r + 1] : blocks;
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(features.rows());
    double weight = 0;
    for (int b = b0; b < b1; ++b) {
      sum += blockFeatures.col(b) * blockWeight[b];
      weight += blockWeight[b];
    }
    out.start[r] = blockStart[b0];
    out.weight[r] = weight;
    out.features.col(r) = sum / weight;
  }
  return out;
}

Eigen::MatrixXd reduceColumns(const TimingReduction& reduction, const Eigen::MatrixXd& perFrame) {
  const int reduced = reduction.reducedCount();
  const int frames = int(perFrame.cols());
  Eigen::MatrixXd out(perFrame.rows(), reduced);
  for (int r = 0; r < reduced; ++r) {
    const int a = std::min(frames, reduction.start[r]);
    const int b = std::min(frames, reducedToOriginal(reduction, r + 1, frames));
    if (b > a)
      out.col(r) = perFrame.middleCols(a, b - a).rowwise().mean();
    else
      out.col(r).setZero();
  }
  return out;
}

int reducedToOriginal(const TimingReduction& reduction, int r, int frames) {
  return r >= reduction.reducedCount() ? frames : reduction.start[r];
}

}  // namespace motionseg
