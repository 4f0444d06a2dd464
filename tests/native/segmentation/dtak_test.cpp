// Frame kernel and DTAK (Eqs. 9, 12-13), including the paper's worked example.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "motionseg/error.h"
#include "motionseg/segmentation/dtak.h"

using namespace motionseg;

namespace {

// k = 1 iff the values are equal: the paper's sigma -> 0 limit.
Eigen::MatrixXd equalityKernel(const std::vector<int>& x, const std::vector<int>& y) {
  Eigen::MatrixXd k(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = 0; j < y.size(); ++j) k(i, j) = x[i] == y[j] ? 1.0 : 0.0;
  return k;
}

FrameKernel equalityFrameKernel(const std::vector<int>& sequence) {
  FrameKernel kernel;
  kernel.n = int(sequence.size());
  for (int a : sequence)
    for (int b : sequence) kernel.values.push_back(a == b ? 1.0f : 0.0f);
  return kernel;
}

}  // namespace

TEST(Dtak, PaperWorkedExampleIsElevenThirteenths) {
  std::vector<int> x = {1, 3, 2, 4, 3, 3}, y = {1, 2, 4, 1, 4, 3, 3};
  EXPECT_DOUBLE_EQ(dtak(equalityKernel(x, y)), 11.0 / 13.0);
  // The same pair as two segments of one sequence, unit weights.
  std::vector<int> both = x;
  both.insert(both.end(), y.begin(), y.end());
  FrameKernel kernel = equalityFrameKernel(both);
  EXPECT_DOUBLE_EQ(segmentDtak(kernel, {}, 0, 6, 6, 13), 11.0 / 13.0);
  EXPECT_DOUBLE_EQ(segmentDtak(kernel, std::vector<double>(13, 1.0), 0, 6, 6, 13), 11.0 / 13.0);
  EXPECT_DOUBLE_EQ(segmentDtak(kernel, {}, 6, 13, 0, 6), 11.0 / 13.0);  // symmetric
  // Uniform weights cancel out.
  EXPECT_DOUBLE_EQ(segmentDtak(kernel, std::vector<double>(13, 3.0), 0, 6, 6, 13), 11.0 / 13.0);
}

TEST(Dtak, SmallCasesByHand) {
  EXPECT_DOUBLE_EQ(dtak(equalityKernel({5}, {5})), 1.0);
  EXPECT_DOUBLE_EQ(dtak(equalityKernel({5}, {6})), 0.0);
  // [1,2] vs [1]: u11 = 2, u21 = 2 + 0 = 2 -> 2/3.
  EXPECT_DOUBLE_EQ(dtak(equalityKernel({1, 2}, {1})), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(dtak(Eigen::MatrixXd(0, 3)), 0.0);
  // A sequence against itself: the diagonal path gives 1.
  EXPECT_DOUBLE_EQ(dtak(equalityKernel({1, 2, 3, 2}, {1, 2, 3, 2})), 1.0);
}

TEST(Dtak, WeightsActLikeRepeatedFrames) {
  // X = [1 (x2), 3], Y = [1, 3] with weights equals expanded X = [1, 1, 3] against [1, 3].
  FrameKernel kernel = equalityFrameKernel({1, 3, 1, 3});
  double weighted = segmentDtak(kernel, {2, 1, 1, 1}, 0, 2, 2, 4);
  double expanded = dtak(equalityKernel({1, 1, 3}, {1, 3}));
  EXPECT_DOUBLE_EQ(weighted, expanded);
  EXPECT_DOUBLE_EQ(weighted, 1.0);
  // A heavy mismatching frame pulls the value down more than a light one.
  FrameKernel other = equalityFrameKernel({1, 2, 1});
  double light = segmentDtak(other, {1, 1, 1}, 0, 2, 2, 3);
  double heavy = segmentDtak(other, {1, 4, 1}, 0, 2, 2, 3);
  EXPECT_LT(heavy, light);
  EXPECT_GE(heavy, 0.0);
}

TEST(Dtak, GaussianKernelValues) {
  Eigen::MatrixXd features(2, 3);
  features << 0, 1, 0,  //
      0, 0, 2;
  FrameKernel kernel = gaussianKernel(features, 1.0);
  ASSERT_EQ(kernel.n, 3);
  EXPECT_FLOAT_EQ(kernel(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(kernel(0, 1), float(std::exp(-0.5)));
  EXPECT_FLOAT_EQ(kernel(1, 0), kernel(0, 1));
  EXPECT_FLOAT_EQ(kernel(0, 2), float(std::exp(-2.0)));
  EXPECT_FLOAT_EQ(kernel(1, 2), float(std::exp(-2.5)));
  EXPECT_THROW(gaussianKernel(features, 0.0), std::invalid_argument);
  EXPECT_THROW(gaussianKernel(Eigen::MatrixXd::Zero(1, kMaxKernelFrames + 1), 1.0), InputError);
}

TEST(Dtak, SegmentDtakRejectsBadRanges) {
  FrameKernel kernel = equalityFrameKernel({1, 2, 3});
  EXPECT_THROW(segmentDtak(kernel, {}, 0, 4, 0, 1), std::invalid_argument);
  EXPECT_THROW(segmentDtak(kernel, {1, 1}, 0, 1, 0, 1), std::invalid_argument);
  EXPECT_DOUBLE_EQ(segmentDtak(kernel, {}, 1, 1, 0, 3), 0.0);
}

TEST(FrameKernel, OnDemandAgreesWithTheMatrix) {
  std::mt19937 rng(3);
  std::normal_distribution<double> value(0.0, 1.0);
  const int n = 70;
  Eigen::MatrixXd features(5, n);
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < 5; ++r) features(r, i) = value(rng);
  const FrameKernel dense = gaussianKernel(features, 1.3);
  const FrameKernel lazy = onDemandGaussianKernel(features, 1.3);
  EXPECT_TRUE(lazy.values.empty());
  ASSERT_EQ(lazy.n, n);
  std::vector<float> scratch;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(lazy(i, i), 1.0f);
    const float* row = lazy.row(i, 10, 60, scratch);
    for (int j = 0; j < n; ++j) {
      EXPECT_NEAR(lazy(i, j), dense(i, j), 2e-6) << i << ", " << j;
      EXPECT_EQ(lazy(i, j), lazy(j, i));
      if (j >= 10 && j < 60) EXPECT_EQ(row[j - 10], lazy(i, j));
    }
  }
  // Columns: several rows at once give each value as asked one by one, for both kinds.
  const std::vector<int> chosen = {3, 4, 5, 40, 41, 69, 0};
  for (const FrameKernel* kernel : {&dense, &lazy}) {
    const KernelColumns columns(*kernel, chosen);
    std::vector<float> rows(5 * chosen.size());
    columns.rows(38, 5, rows.data());
    for (int t = 0; t < 5; ++t)
      for (std::size_t j = 0; j < chosen.size(); ++j)
        EXPECT_EQ(rows[t * chosen.size() + j], (*kernel)(38 + t, chosen[j]));
  }
  // DTAK reads either the same way.
  EXPECT_NEAR(segmentDtak(lazy, {}, 0, 20, 30, 55), segmentDtak(dense, {}, 0, 20, 30, 55), 1e-5);
}
