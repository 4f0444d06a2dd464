// Timing reduction: block sizes, merging of near-identical frames, and the map back to
// original frame numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "motionseg/segmentation/reduction.h"

using namespace motionseg;

namespace {

// 1-D features: still for `hold` frames, then moving by 1 per frame, then still again.
Eigen::MatrixXd holdMoveHold(int hold, int move) {
  Eigen::MatrixXd x(1, 2 * hold + move);
  for (int f = 0; f < x.cols(); ++f) x(0, f) = std::clamp(f - hold, 0, move);
  return x;
}

void expectMapsBack(const TimingReduction& r, int frames) {
  ASSERT_FALSE(r.start.empty());
  EXPECT_EQ(r.start.front(), 0);
  ASSERT_EQ(r.start.size(), r.weight.size());
  ASSERT_EQ(int(r.start.size()), int(r.features.cols()));
  double total = 0;
  for (int i = 0; i < r.reducedCount(); ++i) {
    const int a = reducedToOriginal(r, i, frames), b = reducedToOriginal(r, i + 1, frames);
    EXPECT_LT(a, b);
    EXPECT_DOUBLE_EQ(r.weight[i], b - a);  // a reduced frame stands for exactly its frames
    total += r.weight[i];
  }
  EXPECT_EQ(reducedToOriginal(r, r.reducedCount(), frames), frames);
  EXPECT_DOUBLE_EQ(total, frames);
}

}  // namespace

TEST(Reduction, AutomaticStepIsAboutThirtyFps) {
  EXPECT_EQ(automaticDownsample(120), 4);
  EXPECT_EQ(automaticDownsample(60), 2);
  EXPECT_EQ(automaticDownsample(100), 3);
  EXPECT_EQ(automaticDownsample(30), 1);
  EXPECT_EQ(automaticDownsample(24), 1);
  EXPECT_EQ(automaticDownsample(0), 1);
  EXPECT_EQ(automaticDownsample(std::nan("")), 1);
}

TEST(Reduction, LongTakesKeepTheRatesResolution) {
  // A 20-minute take of changing frames: the same 30 blocks per second as a short one, every
  // frame still accounted for.
  const int frames = 144000;
  Eigen::MatrixXd features(3, frames);
  for (int f = 0; f < frames; ++f) features.col(f) << std::sin(f * 0.01), std::cos(f * 0.013), f % 7;
  const TimingReduction r = reduceTiming(features, 120, {});
  EXPECT_EQ(r.step, 4);
  EXPECT_GT(r.reducedCount(), frames / 4 / 5);  // runs of at most maxRun blocks merged
  double total = 0;
  for (double w : r.weight) total += w;
  EXPECT_DOUBLE_EQ(total, frames);
}

TEST(Reduction, BlocksAreMeansAndWeightsSumToTheFrameCount) {
  Eigen::MatrixXd x(2, 10);
  for (int f = 0; f < 10; ++f) x.col(f) << f, 100.0 * (f % 2);
  TimingReduction r = reduceTiming(x, 120, {4, 0, 5});  // no merging
  EXPECT_EQ(r.step, 4);
  ASSERT_EQ(r.reducedCount(), 3);  // 4 + 4 + 2
  EXPECT_EQ(r.start, (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(r.weight, (std::vector<double>{4, 4, 2}));
  EXPECT_DOUBLE_EQ(r.features(0, 0), 1.5);
  EXPECT_DOUBLE_EQ(r.features(1, 0), 50);
  EXPECT_DOUBLE_EQ(r.features(0, 2), 8.5);
  expectMapsBack(r, 10);
}

TEST(Reduction, MergesStillStretchesInRunsOfAtMostMaxRun) {
  const Eigen::MatrixXd x = holdMoveHold(200, 200);
  TimingReduction r = reduceTiming(x, 120, {4, 0.5, 5});
  expectMapsBack(r, 600);
  // Still stretches: 50 blocks each, merged 5 at a time; moving blocks differ by 4 > 0.5.
  int merged = 0;
  for (int i = 0; i < r.reducedCount(); ++i) {
    EXPECT_LE(r.weight[i], 5 * 4);
    if (r.weight[i] > 4) ++merged;
  }
  EXPECT_EQ(merged, 20);
  EXPECT_EQ(r.reducedCount(), 10 + 50 + 10);
  // Every reduced feature is the mean of the frames it stands for.
  const Eigen::MatrixXd again = reduceColumns(r, x);
  EXPECT_LT((again - r.features).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Reduction, AutomaticThresholdMergesOnlyWhatIsMuchSlowerThanUsual) {
  const Eigen::MatrixXd x = holdMoveHold(400, 400);
  TimingReduction r = reduceTiming(x, 120, {});
  EXPECT_EQ(r.step, 4);
  EXPECT_GT(r.mergeThreshold, 0);
  expectMapsBack(r, 1200);
  // The moving stretch (100 blocks) is never merged, the still ones are.
  int single = 0;
  for (double w : r.weight) single += w == 4;
  EXPECT_GE(single, 100);
  EXPECT_LT(r.reducedCount(), 300);
}

TEST(Reduction, DegenerateInputs) {
  TimingReduction empty = reduceTiming(Eigen::MatrixXd(3, 0), 120, {});
  EXPECT_EQ(empty.reducedCount(), 0);
  TimingReduction one = reduceTiming(Eigen::MatrixXd::Ones(3, 1), 120, {});
  ASSERT_EQ(one.reducedCount(), 1);
  EXPECT_EQ(one.weight[0], 1);
  // A motion that never moves: runs of maxRun blocks, still mapping back exactly.
  TimingReduction still = reduceTiming(Eigen::MatrixXd::Zero(3, 103), 120, {0, 1e-9, 5});
  expectMapsBack(still, 103);
  EXPECT_EQ(still.reducedCount(), 6);  // 26 blocks -> 5 runs of 5 + 1
  EXPECT_THROW(reduceTiming(Eigen::MatrixXd::Zero(1, 4), 120, {-1, -1, 5}), std::invalid_argument);
  EXPECT_THROW(reduceTiming(Eigen::MatrixXd::Zero(1, 4), 120, {0, -1, 0}), std::invalid_argument);
}
