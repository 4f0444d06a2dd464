// Splices (splices.h): a one-frame jump of the pose is one; fast but smooth motion, a still pose's
// jitter and a jump that is the motion's own speed are not. What the pipeline does with them:
// features, the reduction, ACA and the refinement never reach across one, and a splice is a cut.
#include <gtest/gtest.h>

#include <vector>

#include "motionseg/model/key_joints.h"
#include "motionseg/segmentation/aca.h"
#include "motionseg/segmentation/dtak.h"
#include "motionseg/segmentation/features.h"
#include "motionseg/segmentation/pipeline.h"
#include "motionseg/segmentation/reduction.h"
#include "motionseg/segmentation/refine.h"
#include "motionseg/segmentation/splices.h"
#include "pipeline_fixtures.h"

using namespace motionseg;
using namespace motionseg::test;

TEST(Splices, AOneFrameJumpIsASplice) {
  std::vector<double> steps(240, 0.02);  // 0.02 heights a frame: brisk motion at 120 fps
  steps[100] = 0.3;
  EXPECT_EQ(detectSplices(steps, 120), std::vector<int>{100});
  EXPECT_DOUBLE_EQ(stepAround(steps, 100, 12), 0.02);
  // Frame 0 has no step, and the first and last frames are judged on the side they have.
  steps[1] = steps[239] = 0.3;
  EXPECT_EQ(detectSplices(steps, 120), (std::vector<int>{1, 100, 239}));
}

TEST(Splices, FastSmoothMotionIsNotASplice) {
  // A kick: the step grows from 0.01 to 0.2 heights a frame within 0.05 s and falls again.
  std::vector<double> steps(240, 0.01);
  for (int f = 100; f < 112; ++f) steps[f] = 0.01 + 0.19 * (1 - std::abs(f - 106) / 6.0);
  EXPECT_TRUE(detectSplices(steps, 120).empty());
  // Two jumps within 0.1 s of each other are each other's yardstick: a glitch and its return
  // (a marker swapped for a few frames), not a new piece of recording.
  std::vector<double> glitch(240, 0.01);
  glitch[100] = glitch[104] = 0.3;
  EXPECT_TRUE(detectSplices(glitch, 120).empty());
}

TEST(Splices, AStillPoseJittersWithoutSplices) {
  std::vector<double> steps(240, 0.0001);
  steps[100] = 0.005;  // 50 times the jitter, but below minStep (a hundredth of a height)
  EXPECT_TRUE(detectSplices(steps, 120).empty());
  steps[100] = 0.05;
  EXPECT_EQ(detectSplices(steps, 120), std::vector<int>{100});
}

TEST(Splices, TheYardstickSpansATenthOfASecondAtAnyRate) {
  std::vector<double> steps(120, 0.02);
  steps[60] = 0.3;
  steps[57] = 0.1;  // 3 frames away: within 0.1 s at 30 fps
  EXPECT_TRUE(detectSplices(steps, 30).empty());
  steps[57] = 0.02;
  steps[55] = 0.1;  // 5 frames away: beyond it at 30 fps (two jumps), within it at 120 (none)
  EXPECT_EQ(detectSplices(steps, 30), (std::vector<int>{55, 60}));
  EXPECT_TRUE(detectSplices(steps, 120).empty());
  EXPECT_TRUE(detectSplices({}, 120).empty());
}

namespace {

// A walk then a squat whose first frame jumps to a pose the walk never had: two takes played one
// after the other without blending.
Motion splicedTake() {
  Motion m = sequence(120, {{walk, 360}, {squat, 360}});
  for (int f = 360; f < 720; ++f)
    rotationAt(m, f, kThorax) = aroundAxis(Eigen::Vector3d::UnitX(), 0.6) * rotationAt(m, f, kThorax);
  return m;
}

}  // namespace

TEST(Splices, FeaturesFindThemAndReachAcrossNone) {
  const Motion m = splicedTake();
  FeatureOptions options;
  EXPECT_TRUE(extractRawFeatures(m, resolveKeyJoints(m), options).splices.empty());  // not asked for
  options.splices = SpliceOptions{};
  const RawFeatures raw = extractRawFeatures(m, resolveKeyJoints(m), options);
  ASSERT_EQ(raw.splices, std::vector<int>{360});
  EXPECT_GT(raw.poseStep[360], 10 * raw.poseStep[359]);
  // Each piece's features are its own, as if it had been recorded alone: the jump is no motion
  // of the body's, and no smoothing or context window reaches across it.
  const Motion walkAlone = sequence(120, {{walk, 360}});
  Motion squatAlone = sequence(120, {{squat, 360}});
  for (int f = 0; f < 360; ++f)
    rotationAt(squatAlone, f, kThorax) = aroundAxis(Eigen::Vector3d::UnitX(), 0.6) * rotationAt(squatAlone, f, kThorax);
  const RawFeatures walkRaw = extractRawFeatures(walkAlone, resolveKeyJoints(walkAlone));
  const RawFeatures squatRaw = extractRawFeatures(squatAlone, resolveKeyJoints(squatAlone));
  const Eigen::MatrixXd context = contextFeatures(raw, 120, 1.0);
  const Eigen::MatrixXd walkContext = contextFeatures(walkRaw, 120, 1.0),
                        squatContext = contextFeatures(squatRaw, 120, 1.0);
  for (int f : {300, 359}) {
    EXPECT_LT((context.col(f) - walkContext.col(f)).cwiseAbs().maxCoeff(), 1e-9) << f;
    EXPECT_LT((raw.jointVelocity.col(f) - walkRaw.jointVelocity.col(f)).cwiseAbs().maxCoeff(), 1e-9) << f;
  }
  for (int f : {360, 361, 420}) {
    EXPECT_LT((context.col(f) - squatContext.col(f - 360)).cwiseAbs().maxCoeff(), 1e-9) << f;
    EXPECT_LT((raw.rootVelocity.col(f) - squatRaw.rootVelocity.col(f - 360)).cwiseAbs().maxCoeff(), 1e-9) << f;
  }
}

TEST(Splices, AReducedFrameBeginsAtEachBreakAndNoRunCrossesOne) {
  Eigen::MatrixXd features = Eigen::MatrixXd::Zero(2, 40);  // all still: everything would merge
  const TimingReduction whole = reduceTiming(features, 120, {4, -1, 5});
  const TimingReduction broken = reduceTiming(features, 120, {4, -1, 5}, {9, 30});
  for (int f : {9, 30}) EXPECT_TRUE(std::find(broken.start.begin(), broken.start.end(), f) != broken.start.end()) << f;
  EXPECT_TRUE(std::find(whole.start.begin(), whole.start.end(), 9) == whole.start.end());
  double total = 0;
  for (double w : broken.weight) total += w;
  EXPECT_EQ(total, 40);
}

TEST(Splices, NoAcaSegmentReachesAcrossABoundary) {
  // Two behaviours, the change at 20 but a boundary at 12 inside the first: ACA keeps a
  // segment edge at 12 and finds the change.
  Eigen::MatrixXd x(1, 40);
  for (int i = 0; i < 40; ++i) x(0, i) = i < 20 ? 0.0 : 1.0;
  const FrameKernel kernel = gaussianKernel(x, 0.5);
  AcaOptions options;
  options.nmax = 40;
  options.boundaries = {12};
  const AcaResult r = alignedClusterAnalysis(kernel, {}, {{0, 40, 0}}, options);
  bool edge = false;
  for (const Segment& s : r.segments) {
    EXPECT_FALSE(s.start < 12 && s.end > 12) << s.start << "-" << s.end;
    edge = edge || s.start == 12;
  }
  EXPECT_TRUE(edge);
  // Boundaries nearer than nmin to another or to an end hold no segment and are dropped.
  options.nmin = 5;
  options.boundaries = {3, 12, 14, 38};
  EXPECT_NO_THROW(alignedClusterAnalysis(kernel, {}, {{0, 20, 0}, {20, 40, 1}}, options));
}

TEST(Splices, TheRefinementMovesNoCutAcrossOne) {
  Eigen::MatrixXd context(1, 60);
  for (int i = 0; i < 60; ++i) context(0, i) = i < 30 ? 0.0 : 1.0;
  const std::vector<double> weights(60, 4.0);
  std::vector<int> firstFrame(60);
  for (int i = 0; i < 60; ++i) firstFrame[i] = 4 * i;
  // ACA's cut at 24, the frames change at 30, a splice at 27 between them: the cut stops there.
  std::vector<Segment> segments = {{0, 24, 0}, {24, 60, 1}};
  refineCuts(context, weights, firstFrame, 200, segments, nullptr, {27});
  EXPECT_EQ(segments[1].start, 27);
  // A cut at a splice stays.
  segments = {{0, 24, 0}, {24, 60, 1}};
  refineCuts(context, weights, firstFrame, 200, segments, nullptr, {24});
  EXPECT_EQ(segments[1].start, 24);
}

TEST(Splices, ASpliceIsACutOfThePipeline) {
  const Motion m = splicedTake();
  const SegmentationResult r = segmentMotion(m, {});
  ASSERT_EQ(r.splices, std::vector<int>{360});
  bool cut = false;
  for (std::size_t i = 1; i < r.segments.size(); ++i) cut = cut || r.segments[i].start == 360;
  EXPECT_TRUE(cut);
  SegmentationParams without;
  without.additions.splices = false;
  EXPECT_TRUE(segmentMotion(m, without).splices.empty());
}
