// Linking clusters of separate parts (linking.h) on hand-made points whose answer is known.
#include "motionseg/segmentation/linking.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motionseg {
namespace {

// A segment of five points around `centre` (one row), spread +-0.5.
Moments around(double centre) {
  Eigen::MatrixXd points(1, 5);
  for (int p = 0; p < 5; ++p) points(0, p) = centre + (p - 2) * 0.25;
  return momentsOfColumns(points, {}, 0, 5);
}

TEST(Moments, PoolAsTheFramesTheyStandFor) {
  Eigen::MatrixXd points(2, 6);
  points << 0, 1, 2, 3, 4, 5, 1, 1, 1, 4, 4, 4;
  Moments first = momentsOfColumns(points, {}, 0, 2);
  first.add(momentsOfColumns(points, {}, 2, 6));
  const Moments all = momentsOfColumns(points, {}, 0, 6);
  EXPECT_DOUBLE_EQ(first.count, 6);
  EXPECT_TRUE(first.mean.isApprox(all.mean, 1e-12));
  EXPECT_TRUE(first.variance.isApprox(all.variance, 1e-12));
  // Weights count as frames.
  const Moments weighted = momentsOfColumns(points, {1, 1, 1, 1, 1, 3}, 4, 6);
  EXPECT_DOUBLE_EQ(weighted.count, 4);
  EXPECT_DOUBLE_EQ(weighted.mean(0), (4 + 3 * 5) / 4.0);
  EXPECT_EQ(momentsOfColumns(points, {}, 3, 3).count, 0);
}

TEST(Moments, DistanceIsSymmetricAndZeroForOneStillPose) {
  const Moments a = around(0), b = around(1);
  EXPECT_DOUBLE_EQ(momentsDistance(a, b), momentsDistance(b, a));
  EXPECT_LT(momentsDistance(a, around(0.1)), momentsDistance(a, b));
  Eigen::MatrixXd still = Eigen::MatrixXd::Constant(3, 4, 2.0);
  const Moments s = momentsOfColumns(still, {}, 0, 4);
  EXPECT_DOUBLE_EQ(momentsDistance(s, s), 0.0);
  EXPECT_TRUE(std::isinf(momentsDistance(s, Moments{})));
}

TEST(LinkClusters, JoinsNearClustersOfOtherPartsOnly) {
  // Three parts of two clusters each: at 0 and 10, at 0.2 and 5, at 10.3 and 0.1.
  const std::vector<Moments> segments = {around(0), around(10), around(0.2), around(5), around(10.3), around(0.1)};
  const std::vector<int> cluster = {0, 1, 2, 3, 4, 5}, part = {0, 0, 1, 1, 2, 2};
  double threshold = 0;
  std::vector<int> linked = linkParts(segments, cluster, part, 0, &threshold);
  EXPECT_TRUE(std::isfinite(threshold));
  EXPECT_EQ(linked, (std::vector<int>{0, 1, 0, 2, 1, 0}));
  // Two clusters of one part are never joined, however near.
  linked = linkClusters({around(0), around(0.05), around(0.04)}, {0, 1, 2}, {0, 0, 1}, 100);
  EXPECT_NE(linked[0], linked[1]);
  EXPECT_EQ(linked[2], linked[1]);  // the nearer one
  // A threshold of 0 links nothing; a target count links nearest first down to it, within a
  // part only when nothing else is left.
  EXPECT_EQ(linkClusters(segments, cluster, part, 0), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(linkClusters(segments, cluster, part, 0, 2), (std::vector<int>{0, 1, 0, 1, 1, 0}));
  EXPECT_EQ(linkClusters(segments, cluster, part, 0, 1), (std::vector<int>{0, 0, 0, 0, 0, 0}));
  EXPECT_THROW(linkClusters(segments, {0}, part, 1), std::invalid_argument);
}

TEST(SeparatingThreshold, FallsBetweenOwnAndOtherDistances) {
  // Cluster 0: three segments near 0; cluster 1: two near 10.
  const std::vector<Moments> segments = {around(0), around(0.1), around(-0.1), around(10), around(10.2)};
  const std::vector<int> cluster = {0, 0, 0, 1, 1};
  const std::vector<std::vector<int>> both(5, {0, 1});
  const double threshold = separatingThreshold(segments, cluster, both);
  double ownFarthest = 0, otherNearest = 1e9;
  Moments zero, ten;
  for (int s : {0, 1, 2}) zero.add(segments[std::size_t(s)]);
  for (int s : {3, 4}) ten.add(segments[std::size_t(s)]);
  for (int s : {0, 1, 2}) otherNearest = std::min(otherNearest, momentsDistance(segments[std::size_t(s)], ten));
  for (int s : {3, 4}) otherNearest = std::min(otherNearest, momentsDistance(segments[std::size_t(s)], zero));
  ownFarthest = std::max(momentsDistance(segments[0],
                                         [&] {
                                           Moments m = segments[1];
                                           m.add(segments[2]);
                                           return m;
                                         }()),
                         momentsDistance(segments[3], segments[4]));
  EXPECT_GT(threshold, ownFarthest * 0.999);
  EXPECT_LT(threshold, otherNearest);
  // Nothing to compare: every segment is near enough.
  EXPECT_TRUE(std::isinf(separatingThreshold({around(0)}, {0}, {{0}})));
}

}  // namespace
}  // namespace motionseg
