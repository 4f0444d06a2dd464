// Returns to rest (recurrence.h): the pose a take keeps coming back to scores 1, a pose reached
// once scores low and a pose held still counts once; a cut away from rest joins two phases of
// one action, a cut at rest and a splice stay.
#include <gtest/gtest.h>

#include <cmath>

#include "motionseg/segmentation/recurrence.h"

using namespace motionseg;

namespace {

constexpr double kRate = 30;  // frames per second, as the reduced frames of a short-action take
constexpr double kPi = 3.14159265358979323846;

// A two-row pose: rest at (0, 0); an action leaves rest along one direction and comes back,
// passing through a pose of its own at its middle.
struct Take {
  Eigen::MatrixXd poses;
  std::vector<double> seconds;
  std::vector<int> starts;  // each piece's first frame
};

// Pieces one after the other: each a stretch of rest (`restSeconds`), then an action of
// `actionSeconds` whose pose goes out to `direction` times `reach` and back by a half sine, or,
// with `holdSeconds` > 0, goes out and holds there before coming back (going down, lying,
// getting up).
Take pieces(const std::vector<Eigen::Vector2d>& directions, double restSeconds, double actionSeconds,
            double holdSeconds = 0) {
  Take take;
  std::vector<Eigen::Vector2d> frames;
  const int rest = int(std::lround(restSeconds * kRate)), action = int(std::lround(actionSeconds * kRate));
  const int hold = int(std::lround(holdSeconds * kRate));
  for (const Eigen::Vector2d& d : directions) {
    take.starts.push_back(int(frames.size()));
    for (int f = 0; f < rest; ++f) frames.push_back({0.003 * std::sin(f), 0.003 * std::cos(f)});
    for (int f = 0; f < action / 2; ++f) frames.push_back(d * std::sin(kPi / 2 * f / (action / 2)));
    for (int f = 0; f < hold; ++f) frames.push_back(d + Eigen::Vector2d(0.002 * std::sin(f), 0));
    for (int f = action / 2; f < action; ++f) frames.push_back(d * std::sin(kPi / 2 * (action - f) / (action / 2)));
  }
  take.poses.resize(2, int(frames.size()));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    take.poses.col(int(f)) = frames[f];
    take.seconds.push_back(double(f) / kRate);
  }
  return take;
}

std::vector<Eigen::Vector2d> fourDirections() {
  return {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}};
}

TEST(PoseRecurrence, TheRestPoseScoresOneAndAnActionsFarPoseLittle) {
  const Take take = pieces(fourDirections(), 0.6, 1.2);
  const std::vector<double> r = poseRecurrence(take.poses, take.seconds, 0.1);
  ASSERT_EQ(int(r.size()), int(take.poses.cols()));
  // The middle of the first rest and the far pose of the first action.
  const int restFrame = take.starts[1] + 9, farFrame = take.starts[1] + 18 + 18;
  EXPECT_GT(r[std::size_t(restFrame)], 0.8);
  EXPECT_LT(r[std::size_t(farFrame)], 0.3);
  for (double v : r) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

TEST(PoseRecurrence, APoseHeldStillCountsOncePerSecondNotPerFrame) {
  // A hold far from rest (three seconds lying: more frames than all the rests together), after
  // eight short actions from rest.
  Take take = pieces(fourDirections(), 0.3, 1.2);
  const Take lying = pieces({{2, 2}}, 0.3, 1.2, 3.0);
  const int before = int(take.poses.cols());
  take.poses.conservativeResize(2, before + lying.poses.cols());
  take.poses.rightCols(lying.poses.cols()) = lying.poses;
  for (double s : lying.seconds) take.seconds.push_back(before / kRate + s);
  const std::vector<double> r = poseRecurrence(take.poses, take.seconds, 0.1);
  const int holdFrame = before + 9 + 18 + 45;
  EXPECT_LT(r[std::size_t(holdFrame)], 0.4);
  EXPECT_GT(r[std::size_t(take.starts[1] + 4)], 0.8);
}

TEST(PoseRecurrence, IsDeterministicAndChecksItsInput) {
  const Take take = pieces(fourDirections(), 0.6, 1.2);
  EXPECT_EQ(poseRecurrence(take.poses, take.seconds, 0.1), poseRecurrence(take.poses, take.seconds, 0.1));
  EXPECT_THROW(poseRecurrence(take.poses, {0.0}, 0.1), std::invalid_argument);
  EXPECT_THROW(poseRecurrence(take.poses, take.seconds, 0.0), std::invalid_argument);
  EXPECT_EQ(poseRecurrence(Eigen::MatrixXd(2, 1), {0.0}, 0.1), std::vector<double>{0.0});
}

TEST(JoinPhasesAwayFromRest, JoinsACutAtAnActionsFarPoseAndKeepsCutsAtRest) {
  const Take take = pieces(fourDirections(), 0.6, 1.2);
  const std::vector<double> r = poseRecurrence(take.poses, take.seconds, 0.1);
  const std::vector<double> weights(take.seconds.size(), 4.0);
  // The second action cut in two at its far pose (two phases), every other cut at rest.
  const int far = take.starts[1] + 18 + 18, n = int(take.poses.cols());
  std::vector<Segment> segments{{0, take.starts[1] + 18, 0},
                                {take.starts[1] + 18, far, 1},
                                {far, take.starts[2] + 9, 2},
                                {take.starts[2] + 9, n, 3}};
  joinPhasesAwayFromRest(r, take.seconds, weights, 0.15, 0.2, segments);
  ASSERT_EQ(segments.size(), 3u);
  EXPECT_EQ(segments[1].start, take.starts[1] + 18);
  EXPECT_EQ(segments[1].end, take.starts[2] + 9);
  // The heavier phase's cluster: the second phase runs on into the next rest.
  EXPECT_EQ(segments[1].cluster, 2);
  EXPECT_EQ(segments[2].start, take.starts[2] + 9);
}

TEST(JoinPhasesAwayFromRest, ASpliceStaysAndJoinedNeighboursOfOneClusterBecomeOne) {
  const Take take = pieces(fourDirections(), 0.6, 1.2);
  const std::vector<double> r = poseRecurrence(take.poses, take.seconds, 0.1);
  const std::vector<double> weights(take.seconds.size(), 1.0);
  const int far = take.starts[1] + 36, n = int(take.poses.cols());
  std::vector<Segment> atSplice{{0, far, 0}, {far, n, 1}};
  joinPhasesAwayFromRest(r, take.seconds, weights, 0.15, 0.2, atSplice, {far});
  EXPECT_EQ(atSplice.size(), 2u);
  // The cut at the far pose goes, the rest of the take (cluster 0) outweighs the first phase, and
  // the joined segment is then one with the first.
  std::vector<Segment> sameAround{{0, take.starts[1] + 18, 0}, {take.starts[1] + 18, far, 1}, {far, n, 0}};
  joinPhasesAwayFromRest(r, take.seconds, weights, 0.15, 0.2, sameAround);
  ASSERT_EQ(sameAround.size(), 1u);
  EXPECT_EQ(sameAround[0].end, n);
  EXPECT_EQ(sameAround[0].cluster, 0);
}

}  // namespace
