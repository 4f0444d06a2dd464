// ACA's dynamic programme at sizes the brute-force test (aca_test.cpp) cannot reach: nmax
// values that take each block width of the float tables in aca.cpp (one narrow block, one
// full block, several blocks), against a plain double-precision DP built from segmentDtak.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "aca_reference.h"
#include "motionseg/segmentation/aca.h"
#include "motionseg/segmentation/dtak.h"

using namespace motionseg;

namespace {

// Smooth random-walk features with a few abrupt changes, like motion after reduction.
Eigen::MatrixXd walkFeatures(int n, std::mt19937& rng) {
  std::normal_distribution<double> step(0.0, 0.15);
  Eigen::MatrixXd features(3, n);
  Eigen::Vector3d x(0, 0, 0);
  for (int i = 0; i < n; ++i) {
    if (i % 37 == 0) x = Eigen::Vector3d(step(rng), step(rng), step(rng)) * 10;
    x += Eigen::Vector3d(step(rng), step(rng), step(rng));
    features.col(i) = x;
  }
  return features;
}

}  // namespace

TEST(AcaBlocks, DynamicProgrammeMatchesDoubleReferenceForEveryBlockWidth) {
  std::mt19937 rng(5);
  const int n = 96;
  const Eigen::MatrixXd features = walkFeatures(n, rng);
  const FrameKernel kernel = gaussianKernel(features, 1.5);
  std::vector<double> weights(n);
  for (double& w : weights) w = 1 + int(rng() % 4);
  const std::vector<Segment> centres = {{0, 20, 0}, {20, 45, 1}, {45, 60, 0}, {60, 80, 2}, {80, n, 1}};

  for (int nmax : {6, 12, 40, 70}) {
    AcaOptions options;
    options.nmin = 3;
    options.nmax = nmax;
    const AcaStep step = acaDynamicProgramming(kernel, weights, centres, options);

    // Reference: the same recursion over end frames, every candidate scored in double.
    std::vector<double> best(n + 1, std::numeric_limits<double>::infinity());
    best[0] = 0;
    for (int v = 1; v <= n; ++v)
      for (int s = std::max(0, v - nmax); s <= v - options.nmin; ++s) {
        if (!std::isfinite(best[s])) continue;
        for (int c = 0; c < 3; ++c)
          best[v] = std::min(best[v], best[s] + test::distanceToMean(kernel, weights, s, v, centres, c));
      }
    ASSERT_TRUE(std::isfinite(best[n])) << "nmax " << nmax;
    // Float cells may break a near-tie differently; the optimum's value may not differ by more
    // than their rounding.
    EXPECT_NEAR(step.objective, best[n], 1e-6 * std::abs(best[n])) << "nmax " << nmax;

    // The reported objective is the exact one of the reported segmentation.
    double check = 0;
    int expectedStart = 0;
    for (const auto& segment : step.segments) {
      EXPECT_EQ(segment.start, expectedStart);
      EXPECT_GE(segment.end - segment.start, options.nmin);
      EXPECT_LE(segment.end - segment.start, nmax);
      check += test::distanceToMean(kernel, weights, segment.start, segment.end, centres, segment.cluster);
      expectedStart = segment.end;
    }
    EXPECT_EQ(expectedStart, n);
    EXPECT_NEAR(check, step.objective, 1e-9 * std::max(1.0, std::abs(check))) << "nmax " << nmax;
  }
}
