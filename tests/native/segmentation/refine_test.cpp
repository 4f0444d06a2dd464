// Cut refinement after ACA (refine.h): cuts move to where the frames change cluster, within
// reach, never emptying a segment, to the middle of a gradual change, and stay put when nothing
// favours a move.
#include <gtest/gtest.h>
#include <array>

#include <stdexcept>

#include "motionseg/segmentation/refine.h"

using namespace motionseg;

namespace {

// One context feature per reduced frame: 0 for [0, change), 1 after; each reduced frame
// stands for 4 original frames.
struct Steps {
  Eigen::MatrixXd context;
  std::vector<double> weights;
  std::vector<int> firstFrame;
};

Steps twoBehaviours(int n, int change) {
  Steps s{Eigen::MatrixXd(1, n), std::vector<double>(n, 4.0), std::vector<int>(n)};
  for (int i = 0; i < n; ++i) {
    s.context(0, i) = i < change ? 0.0 : 1.0;
    s.firstFrame[i] = 4 * i;
  }
  return s;
}

}  // namespace

TEST(RefineCuts, MovesACutToWhereTheFramesChange) {
  const Steps s = twoBehaviours(120, 60);
  for (int cut : {50, 70}) {
    std::vector<Segment> segments = {{0, cut, 0}, {cut, 120, 1}};
    refineCuts(s.context, s.weights, s.firstFrame, 60.0, segments);  // reach 15 reduced frames
    EXPECT_EQ(segments[0].end, 60) << "from " << cut;
    EXPECT_EQ(segments[1].start, 60) << "from " << cut;
    EXPECT_EQ(segments[0].cluster, 0);
    EXPECT_EQ(segments[1].cluster, 1);
  }
}

TEST(RefineCuts, StaysWithinReach) {
  const Steps s = twoBehaviours(120, 60);
  std::vector<Segment> segments = {{0, 40, 0}, {40, 120, 1}};
  refineCuts(s.context, s.weights, s.firstFrame, 8.0, segments);  // 2 reduced frames
  EXPECT_EQ(segments[0].end, 42);
  EXPECT_EQ(segments[1].start, 42);
  segments = {{0, 40, 0}, {40, 120, 1}};
  refineCuts(s.context, s.weights, s.firstFrame, 0.0, segments);
  EXPECT_EQ(segments[0].end, 40);
}

TEST(RefineCuts, NeverEmptiesASegment) {
  // The middle segment is labelled cluster 1 but its frames look like cluster 0's: the cuts
  // around it may shrink it to one frame, not remove it.
  const Steps s = twoBehaviours(120, 60);
  std::vector<Segment> segments = {{0, 20, 0}, {20, 24, 1}, {24, 40, 2}, {40, 120, 1}};
  refineCuts(s.context, s.weights, s.firstFrame, 400.0, segments);
  ASSERT_EQ(segments.size(), 4u);
  int expected = 0;
  for (const Segment& seg : segments) {
    EXPECT_EQ(seg.start, expected);
    EXPECT_GT(seg.end, seg.start);
    expected = seg.end;
  }
  EXPECT_EQ(expected, 120);
  EXPECT_EQ(segments[3].start, 60);  // the last cut still finds the change
}

TEST(RefineCuts, AGradualChangeIsCutInItsMiddle) {
  // The context ramps from behaviour 0 (value 0) to behaviour 1 (value 1) over frames 40-80,
  // as a +-1 s window does across a transition; ACA's cut at 45 moves to the middle.
  Steps s = twoBehaviours(120, 60);
  for (int i = 40; i < 80; ++i) s.context(0, i) = (i - 40 + 0.5) / 40.0;
  std::vector<Segment> segments = {{0, 45, 0}, {45, 120, 1}};
  refineCuts(s.context, s.weights, s.firstFrame, 200.0, segments);
  // Means: cluster 0 over 0-44 is 0.0069, cluster 1 over 45-119 0.7958: the nearer mean
  // switches where the ramp crosses their midpoint, 0.4014, between frames 55 (0.3875) and
  // 56 (0.4125).
  EXPECT_EQ(segments[1].start, 56);
}

TEST(RefineCuts, NothingToGoOnLeavesTheCut) {
  // Every frame alike: all cut positions score the same, and a tie keeps the original.
  const Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3, 80);
  std::vector<double> weights(80, 2.0);
  std::vector<int> first(80);
  for (int i = 0; i < 80; ++i) first[i] = 2 * i;
  std::vector<Segment> segments = {{0, 33, 0}, {33, 80, 1}};
  refineCuts(x, weights, first, 100.0, segments);
  EXPECT_EQ(segments[0].end, 33);
  // One segment: nothing to refine.
  std::vector<Segment> one = {{0, 80, 0}};
  refineCuts(x, weights, first, 100.0, one);
  EXPECT_EQ(one[0].end, 80);
}

TEST(RefineCuts, RejectsInconsistentInput) {
  const Steps s = twoBehaviours(40, 20);
  std::vector<Segment> gap = {{0, 10, 0}, {12, 40, 1}};
  EXPECT_THROW(refineCuts(s.context, s.weights, s.firstFrame, 10.0, gap), std::invalid_argument);
  std::vector<Segment> shortCover = {{0, 10, 0}, {10, 30, 1}};
  EXPECT_THROW(refineCuts(s.context, s.weights, s.firstFrame, 10.0, shortCover), std::invalid_argument);
  std::vector<Segment> fine = {{0, 10, 0}, {10, 40, 1}};
  EXPECT_THROW(refineCuts(s.context, {1.0, 2.0}, s.firstFrame, 10.0, fine), std::invalid_argument);
  EXPECT_THROW(refineCuts(s.context, s.weights, s.firstFrame, -1.0, fine), std::invalid_argument);
}

TEST(AbsorbShortBehaviours, AShortBehaviourJoinsTheNeighbourItResembles) {
  // Context 0 for A, 1 for B; a short run at 0.9 between them goes to B, at 0.1 to A.
  Eigen::MatrixXd x(1, 30);
  for (int i = 0; i < 30; ++i) x(0, i) = i < 12 ? 0.0 : i < 15 ? 0.9 : 1.0;
  const std::vector<double> weights(30, 4.0);  // each reduced frame stands for 4 frames
  std::vector<Segment> segments = {{0, 12, 0}, {12, 15, 2}, {15, 30, 1}};
  absorbShortBehaviours(x, weights, 20.0, segments);  // 12 frames < 20
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[1].start, 12);
  EXPECT_EQ(segments[1].cluster, 1);
  for (int i = 12; i < 15; ++i) x(0, i) = 0.1;
  segments = {{0, 12, 0}, {12, 15, 2}, {15, 30, 1}};
  absorbShortBehaviours(x, weights, 20.0, segments);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].end, 15);
  EXPECT_EQ(segments[0].cluster, 0);
  // Long enough (12 frames against a minimum of 12): kept. No minimum: nothing changes.
  segments = {{0, 12, 0}, {12, 15, 2}, {15, 30, 1}};
  absorbShortBehaviours(x, weights, 12.0, segments);
  EXPECT_EQ(segments.size(), 3u);
  absorbShortBehaviours(x, weights, 0.0, segments);
  EXPECT_EQ(segments.size(), 3u);
  // Shortest first, and a behaviour between two visits of one cluster joins them into one.
  segments = {{0, 12, 0}, {12, 13, 1}, {13, 30, 0}};
  absorbShortBehaviours(x, weights, 20.0, segments);
  ASSERT_EQ(segments.size(), 1u);
  EXPECT_EQ(segments[0].end, 30);
}

TEST(AbsorbShortBehaviours, AWholeSplicedPieceStaysAndNoneGoesAcrossASplice) {
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(1, 30);
  const std::vector<double> weights(30, 4.0);
  // [12, 15) between two splices is a whole piece of recording: a short action, kept.
  std::vector<Segment> segments = {{0, 12, 0}, {12, 15, 1}, {15, 30, 2}};
  absorbShortBehaviours(x, weights, 20.0, segments, {12, 15});
  EXPECT_EQ(segments.size(), 3u);
  // A splice at its start only: it can go forward, not back.
  for (int i = 0; i < 12; ++i) x(0, i) = 0.5;  // it resembles the segment before...
  segments = {{0, 12, 0}, {12, 15, 1}, {15, 30, 2}};
  absorbShortBehaviours(x, weights, 20.0, segments, {12});
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_EQ(segments[0].end, 12);  // ...but the splice keeps it from there
  EXPECT_EQ(segments[1].cluster, 2);
  // The first segment of the take, up to a splice, is a whole piece too.
  segments = {{0, 3, 0}, {3, 30, 1}};
  absorbShortBehaviours(x, weights, 20.0, segments, {3});
  EXPECT_EQ(segments.size(), 2u);
  EXPECT_THROW(absorbShortBehaviours(x, {1.0}, 20.0, segments), std::invalid_argument);
}

TEST(MergeFixedSuccessions, PhasesInAFixedOrderBecomeOneBehaviour) {
  // 0 | 1 2 | 3 | 1 2 | 0: cluster 1 (going down) is always followed by 2 (getting up), and 2
  // always follows 1, twice: one behaviour. 0 and 3 come and go in no fixed order.
  std::vector<Segment> s = {{0, 4, 0}, {4, 6, 1}, {6, 8, 2}, {8, 12, 3}, {12, 14, 1}, {14, 16, 2}, {16, 20, 0}};
  mergeFixedSuccessions(s, {}, 2);
  const std::vector<std::array<int, 3>> merged = {{0, 4, 0}, {4, 8, 1}, {8, 12, 3}, {12, 16, 1}, {16, 20, 0}};
  ASSERT_EQ(s.size(), merged.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    EXPECT_EQ((std::array<int, 3>{s[i].start, s[i].end, s[i].cluster}), merged[i]) << "segment " << i;
  // Once is no evidence of an order.
  std::vector<Segment> once = {{0, 4, 0}, {4, 6, 1}, {6, 8, 2}, {8, 12, 3}};
  mergeFixedSuccessions(once, {}, 2);
  EXPECT_EQ(once.size(), 4u);
  // 1 is followed by 2 twice but once by 3: no fixed order.
  std::vector<Segment> varied = {{0, 2, 1}, {2, 4, 2}, {4, 6, 1}, {6, 8, 2}, {8, 10, 1}, {10, 12, 3}};
  mergeFixedSuccessions(varied, {}, 2);
  EXPECT_EQ(varied.size(), 6u);
  // 2 also follows 0 once: 2 does not always come from 1.
  std::vector<Segment> shared = {{0, 2, 1}, {2, 4, 2}, {4, 6, 1}, {6, 8, 2}, {8, 10, 0}, {10, 12, 2}};
  mergeFixedSuccessions(shared, {}, 2);
  EXPECT_EQ(shared.size(), 6u);
}

TEST(MergeFixedSuccessions, ASpliceIsNoSuccession) {
  // 1 then 2 twice, but the second time 2 begins a new piece of recording (clips played one after
  // another): an order of the clips, not of the behaviour.
  std::vector<Segment> s = {{0, 4, 1}, {4, 8, 2}, {8, 12, 0}, {12, 16, 1}, {16, 20, 2}};
  mergeFixedSuccessions(s, {16}, 2);
  EXPECT_EQ(s.size(), 5u);
  mergeFixedSuccessions(s, {8}, 2);
  EXPECT_EQ(s.size(), 3u);
}

// Two behaviours joined smoothly (hand-made frames: a plateau, a 10-frame ramp, another plateau,
// each frame a little noisy), with the cut given 20 frames late and a one-off third cluster in
// the second behaviour: decoded, the cut is within the ramp and the stray cluster is gone.
TEST(DecodeByClusters, CutsWhereEachFrameBelongsAndDropsAStray) {
  constexpr int n = 120;
  Eigen::MatrixXd space(2, n);
  for (int i = 0; i < n; ++i) {
    const double t = std::clamp((i - 55) / 10.0, 0.0, 1.0);
    const double wobble = 0.05 * std::sin(1.7 * i);
    space.col(i) << t + wobble, 1 - t - wobble;
  }
  const std::vector<double> weights(n, 4.0);
  std::vector<Segment> segments = {{0, 80, 0}, {80, 95, 1}, {95, 100, 2}, {100, n, 1}};
  decodeByClusters(space, weights, 4, 0.25, 30, segments);
  ASSERT_EQ(segments.size(), 2u);
  EXPECT_GE(segments[1].start, 55);
  EXPECT_LE(segments[1].start, 65);
  EXPECT_EQ(segments.back().end, n);
  // A switch at a splice is free, and no window reaches across it: the plateau before the ramp,
  // spliced at 30 and given there to a cluster of its own, keeps that cut.
  std::vector<Segment> spliced = {{0, 30, 0}, {30, 60, 1}, {60, n, 2}};
  for (int i = 0; i < 30; ++i) space.col(i) << 3.0, 3.0;
  decodeByClusters(space, weights, 4, 0.25, 30, spliced, {30});
  EXPECT_TRUE(tilesFrames(spliced, n));
  ASSERT_GE(spliced.size(), 2u);
  EXPECT_EQ(spliced[1].start, 30);
}

// Where the frames alone leave the cut anywhere (a stretch halfway between two behaviours, as
// near the one as the other), the change statistic says where the motion turned: a cut is
// cheapest at its peak, and the decoding cuts there, wherever in the stretch it is.
TEST(DecodeByClusters, ACutGoesWhereTheMotionChanges) {
  constexpr int n = 130;
  Eigen::MatrixXd space(1, n);
  for (int i = 0; i < n; ++i) space(0, i) = (i < 50 ? 0.0 : i < 80 ? 0.5 : 1.0) + 0.02 * std::sin(1.7 * i);
  const std::vector<double> weights(n, 4.0);
  const std::vector<Segment> given = {{0, 65, 0}, {65, n, 1}};
  for (int peak : {52, 65, 78}) {
    std::vector<double> change(n, 0.1);
    change[std::size_t(peak)] = 1.0;  // the cut before reduced frame `peak`
    std::vector<Segment> guided = given;
    decodeByClusters(space, weights, 2, 0.25, 30, guided, {}, change);
    ASSERT_EQ(guided.size(), 2u) << peak;
    EXPECT_EQ(guided[1].start, peak);
  }
  // A profile of another length is a caller's bug.
  std::vector<Segment> again = given;
  EXPECT_THROW(decodeByClusters(space, weights, 2, 0.25, 30, again, {}, std::vector<double>(n - 1, 1.0)),
               std::invalid_argument);
}
