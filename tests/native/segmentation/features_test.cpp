// Frame features: what the centre distances measure, invariance to where the performer stands
// and faces, independence from frame rate and units, the group scaling, the context window.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "motionseg/model/key_joints.h"
#include "motionseg/segmentation/features.h"
#include "pipeline_fixtures.h"

using namespace motionseg;
using namespace motionseg::test;

namespace {

RawFeatures featuresOf(const Motion& m) { return extractRawFeatures(m, resolveKeyJoints(m)); }

double maxAbsDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  return (a - b).cwiseAbs().maxCoeff();
}

Motion walkThenPunch(double fps) { return sequence(fps, {{walk, int(2 * fps)}, {punch, int(2 * fps)}}); }

}  // namespace

TEST(Features, CentreDistancesAreRootToTipOverHeight) {
  Motion m = fixtureSkeleton(120, 3);
  RawFeatures raw = featuresOf(m);
  ASSERT_EQ(raw.centre.rows(), kCentreRows);
  ASSERT_EQ(raw.centre.cols(), 3);
  EXPECT_EQ(raw.verticalAxis, 1);
  // Rest pose: the left foot tip is at (9, -86, 12) from the root (legs 42 + 40 + 4).
  const double foot = Eigen::Vector3d(9, -86, 12).norm();
  EXPECT_NEAR(raw.centre(8, 0) * raw.bodyHeight, foot, 1e-9);
  // The left wrist tip: (16 + 28 + 25 + 8, 46, 0).
  EXPECT_NEAR(raw.centre(2, 0) * raw.bodyHeight, Eigen::Vector3d(77, 46, 0).norm(), 1e-9);
  // A motion that never moves has zero velocity everywhere.
  EXPECT_EQ(raw.rootVelocity.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(raw.jointVelocity.cwiseAbs().maxCoeff(), 0.0);
}

TEST(Features, VerticalAxisFollowsTheLegsNotTheArmSpan) {
  // Arms three times as long: the T-pose is far wider (x) than tall (y).
  Motion wide = fixtureSkeleton(120, 1, 3.0);
  EXPECT_EQ(restVerticalAxis(wide, resolveKeyJoints(wide)), 1);
  // The same skeleton with Z up (rest offsets rotated so y -> z).
  const Eigen::Matrix3d yToZ = aroundAxis(Eigen::Vector3d::UnitX(), kPi / 2).toRotationMatrix();
  for (Joint& j : wide.joints) {
    j.offset = yToZ * j.offset;
    j.tip = yToZ * j.tip;
  }
  EXPECT_EQ(restVerticalAxis(wide, resolveKeyJoints(wide)), 2);
}

TEST(Features, InvariantToRootTranslationAndHeading) {
  const Motion original = walkThenPunch(120);
  Motion moved = original;
  // Stand somewhere else and face another way: rotate the whole performance about the
  // vertical through the origin, then shift it. Only the root carries the global transform.
  const Eigen::Quaterniond heading = aroundAxis(Eigen::Vector3d::UnitY(), 2.1);
  const Eigen::Vector3d shift(350, 0, -1200);
  for (int f = 0; f < moved.frameCount; ++f) {
    rotationAt(moved, f, kRoot) = heading * rotationAt(moved, f, kRoot);
    translationAt(moved, f, kRoot) = heading * translationAt(moved, f, kRoot) + shift;
  }
  const RawFeatures a = featuresOf(original), b = featuresOf(moved);
  EXPECT_LT(maxAbsDifference(a.centre, b.centre), 1e-9);
  EXPECT_LT(maxAbsDifference(a.rootVelocity, b.rootVelocity), 1e-9);
  EXPECT_LT(maxAbsDifference(a.jointVelocity, b.jointVelocity), 1e-9);
  EXPECT_LT(maxAbsDifference(a.bodyPosition, b.bodyPosition), 1e-9);
  EXPECT_LT(maxAbsDifference(combineFeatures(a), combineFeatures(b)), 1e-9);
}

TEST(Features, BodyPositionsTellAHandHeldOutFromOneAtTheSide) {
  // Frame 0 the rest T-pose; frame 1 the left arm turned to point forward (+Z: the fixture's
  // left is +X and up +Y). The wrist's distance from the root hardly tells the two apart; its
  // forward, sideways and up do.
  Motion m = fixtureSkeleton(120, 2);
  rotationAt(m, 1, kLHumerus) = aroundAxis(Eigen::Vector3d::UnitY(), -kPi / 2);
  const RawFeatures raw = featuresOf(m);
  ASSERT_EQ(raw.bodyPosition.rows(), kBodyPositionRows);
  const double h = raw.bodyHeight;
  constexpr int lwrist = 3 * 2, rwrist = 3 * 5;
  EXPECT_NEAR(raw.bodyPosition(lwrist + 0, 0) * h, 0, 1e-9);   // forward
  EXPECT_NEAR(raw.bodyPosition(lwrist + 1, 0) * h, 77, 1e-9);  // sideways
  EXPECT_NEAR(raw.bodyPosition(lwrist + 2, 0) * h, 46, 1e-9);  // up
  EXPECT_NEAR(raw.bodyPosition(lwrist + 0, 1) * h, 61, 1e-9);
  EXPECT_NEAR(raw.bodyPosition(lwrist + 1, 1) * h, 16, 1e-9);
  EXPECT_NEAR(raw.bodyPosition(lwrist + 2, 1) * h, 46, 1e-9);
  // Sideways is a distance to either side: the right wrist of the T-pose mirrors the left.
  EXPECT_NEAR(raw.bodyPosition(rwrist + 1, 0), raw.bodyPosition(lwrist + 1, 0), 1e-12);
  // In the context they follow the behaviour rows, named, and the mirror maps them exactly.
  const Eigen::MatrixXd context = contextFeatures(raw, 120, 0, true);
  ASSERT_EQ(context.rows(), kPositionContextRows);
  EXPECT_EQ(context(kContextRows + lwrist + 1, 1), raw.bodyPosition(lwrist + 1, 1));
  EXPECT_EQ(context.topRows(kContextRows), contextFeatures(raw, 120, 0));
  const std::vector<std::string> names = contextRowNames(true);
  ASSERT_EQ(int(names.size()), kPositionContextRows);
  EXPECT_EQ(names[std::size_t(kContextRows + lwrist + 1)], "lwrist sideways");
  const std::vector<int> mirror = contextMirrorRows(true);
  ASSERT_EQ(int(mirror.size()), kPositionContextRows);
  EXPECT_EQ(mirror[std::size_t(kContextRows + lwrist + 2)], kContextRows + rwrist + 2);
  for (int r = 0; r < kPositionContextRows; ++r) EXPECT_EQ(mirror[std::size_t(mirror[std::size_t(r)])], r) << r;
}

TEST(Features, IndependentOfUnitsAndFrameRate) {
  const Motion cm = walkThenPunch(120);
  // Same performance in metres: every length / 100.
  Motion metres = cm;
  for (Joint& j : metres.joints) {
    j.offset /= 100;
    j.tip /= 100;
  }
  for (auto& t : metres.translations) t /= 100;
  const RawFeatures a = featuresOf(cm), b = featuresOf(metres);
  EXPECT_LT(maxAbsDifference(a.centre, b.centre), 1e-9);
  EXPECT_LT(maxAbsDifference(a.rootVelocity, b.rootVelocity), 1e-9);

  // Same performance sampled at 60 fps: velocities are per second, so they agree with every
  // other 120 fps frame up to the finite-difference error.
  const Motion slow = walkThenPunch(60);
  const RawFeatures c = featuresOf(slow);
  double worstSpeed = 0, typicalSpeed = 0;
  for (int f = 20; f < slow.frameCount - 20; ++f) {
    worstSpeed = std::max(worstSpeed, (c.jointVelocity.col(f) - a.jointVelocity.col(2 * f)).norm());
    typicalSpeed = std::max(typicalSpeed, a.jointVelocity.col(2 * f).norm());
  }
  EXPECT_GT(typicalSpeed, 1.0);  // rad/s: the limbs really move
  EXPECT_LT(worstSpeed, 0.1 * typicalSpeed);
  EXPECT_NEAR(c.rootVelocity(0, 60), a.rootVelocity(0, 120), 0.02 * a.rootVelocity(0, 120));
}

TEST(Features, RootSpeedIsHorizontalAndPerSecond) {
  const Motion m = sequence(120, {{walk, 240}});
  const RawFeatures raw = featuresOf(m);
  // 100 cm/s forward; the body height is the rest skeleton's, about 186 cm.
  EXPECT_NEAR(raw.rootVelocity(0, 120) * raw.bodyHeight, 100.0, 1.0);
  // The vertical bob averages out over the smoothing window but is not lost entirely.
  EXPECT_LT(std::abs(raw.rootVelocity(1, 120) * raw.bodyHeight), 30.0);
}

TEST(Features, CombinedGroupsHaveUnitSpreadAndConstantGroupsStayFinite) {
  const Motion m = walkThenPunch(120);
  const RawFeatures raw = featuresOf(m);
  const Eigen::MatrixXd x = combineFeatures(raw);
  ASSERT_EQ(x.rows(), kFeatureRows);
  auto spread = [&](int first, int rows) {
    Eigen::MatrixXd g = x.middleRows(first, rows);
    Eigen::VectorXd mean = g.rowwise().mean();
    return std::sqrt((g.colwise() - mean).squaredNorm() / double(g.cols()));
  };
  EXPECT_NEAR(spread(0, kCentreRows), 1.0, 1e-9);
  EXPECT_NEAR(spread(kCentreRows, kRootVelocityRows), 1 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(spread(kCentreRows + kRootVelocityRows, kJointVelocityRows), 1 / std::sqrt(2.0), 1e-9);
  const Eigen::MatrixXd doubled = combineFeatures(raw, 2.0);
  EXPECT_NEAR((doubled.bottomRows(kJointVelocityRows) - 2 * x.bottomRows(kJointVelocityRows)).cwiseAbs().maxCoeff(), 0,
              1e-12);

  const RawFeatures still = featuresOf(fixtureSkeleton(120, 50));
  const Eigen::MatrixXd y = combineFeatures(still);
  EXPECT_TRUE(y.allFinite());
  EXPECT_DOUBLE_EQ(frameDistance(y, 0, 49), 0.0);
}

TEST(Features, ContextIsSteadyWithinAPeriodicBehaviour) {
  const Motion m = sequence(120, {{walk, 600}, {punch, 600}});
  const RawFeatures raw = featuresOf(m);
  const Eigen::MatrixXd context = contextFeatures(raw, m.fps, 1.0);
  ASSERT_EQ(context.rows(), kContextRows);
  // Inside each behaviour (a window away from the cut) the context hardly changes, while the
  // frame features go round their cycle; across the cut it changes a lot.
  auto range = [&](const Eigen::MatrixXd& x, int a, int b) {
    double worst = 0;
    for (int f = a; f < b; ++f) worst = std::max(worst, (x.col(f) - x.col(a)).norm());
    return worst;
  };
  const double withinWalk = range(context, 130, 470), withinPunch = range(context, 730, 1070);
  const double across = (context.col(300) - context.col(900)).norm();
  EXPECT_LT(withinWalk, 0.1 * across);
  EXPECT_LT(withinPunch, 0.1 * across);
  const Eigen::MatrixXd frame = combineFeatures(raw);
  EXPECT_GT(range(frame, 130, 470), 5 * withinWalk / across * (frame.col(300) - frame.col(900)).norm());
}

TEST(Features, UprightnessTellsLyingFromStanding) {
  // Standing: the shoulders straight above the root. Lying on the back: the root turned a
  // quarter about X, the shoulders level with it; the distances from the root are the same.
  Motion m = fixtureSkeleton(120, 2);
  rotationAt(m, 1, kRoot) = aroundAxis(Eigen::Vector3d::UnitX(), -kPi / 2);
  const RawFeatures raw = featuresOf(m);
  EXPECT_NEAR(raw.upright[0], 1.0, 1e-9);
  EXPECT_NEAR(raw.upright[1], 0.0, 1e-9);
  EXPECT_LT((raw.centre.col(0) - raw.centre.col(1)).norm(), 1e-9);
  // It is the context's last row, the same whichever way the performer faces.
  const Eigen::MatrixXd context = contextFeatures(raw, 120, 0);
  EXPECT_EQ(context(kContextRows - 1, 1), raw.upright[1]);
  EXPECT_EQ(contextRowNames().back(), "trunk uprightness");
  Motion turned = m;
  for (int f = 0; f < 2; ++f)
    rotationAt(turned, f, kRoot) = aroundAxis(Eigen::Vector3d::UnitY(), 1.0) * rotationAt(turned, f, kRoot);
  const RawFeatures turnedRaw = featuresOf(turned);
  EXPECT_NEAR(turnedRaw.upright[1], raw.upright[1], 1e-9);
}

TEST(Features, ContextMirrorSwapsLeftAndRight) {
  const std::vector<int> mirror = contextMirrorRows();
  ASSERT_EQ(int(mirror.size()), kContextRows);
  for (int r = 0; r < kContextRows; ++r) EXPECT_EQ(mirror[mirror[r]], r) << r;  // an involution
  // lhumerus (0) <-> rhumerus (3), lfoot (8) <-> rfoot (11), in both the centre distances and
  // the angular speeds; the root's rows stay.
  EXPECT_EQ(mirror[0], 3);
  EXPECT_EQ(mirror[8], 11);
  EXPECT_EQ(mirror[kCentreRows + 2], kCentreRows + 5);
  EXPECT_EQ(mirror[kContextRows - 3], kContextRows - 3);  // root speed
  EXPECT_EQ(mirror[kContextRows - 2], kContextRows - 2);
  EXPECT_EQ(mirror[kContextRows - 1], kContextRows - 1);  // uprightness
}

TEST(Features, EmptyAndSingleFrameMotions) {
  Motion none = fixtureSkeleton(120, 0);
  RawFeatures a = featuresOf(none);
  EXPECT_EQ(a.centre.cols(), 0);
  EXPECT_EQ(combineFeatures(a).cols(), 0);
  Motion one = fixtureSkeleton(120, 1);
  RawFeatures b = featuresOf(one);
  EXPECT_EQ(b.centre.cols(), 1);
  EXPECT_TRUE(combineFeatures(b).allFinite());
  EXPECT_TRUE(contextFeatures(b, 120, 1.0).allFinite());
}

TEST(Features, FrameDistancesHaveTheBitsOfFrameDistance) {
  // Odd sizes, so that no SIMD width divides them, and values of every magnitude.
  for (int rows : {1, 7, 51}) {
    Eigen::MatrixXd x(rows, 37);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < x.cols(); ++c) x(r, c) = std::sin(1.7 * r + 0.37 * c * c) * std::pow(10.0, (r + c) % 7 - 3);
    const FrameDistances distances(x);
    ASSERT_EQ(distances.frames(), 37);
    std::vector<double> out(37);
    for (int i = 0; i < x.cols(); ++i) {
      const int first = i % 5, last = 37 - i % 3;
      distances.euclidean(i, first, last, out.data());
      for (int j = first; j < last; ++j) EXPECT_EQ(out[j - first], frameDistance(x, i, j)) << i << " " << j;
      distances.squared(i, first, last, out.data());
      for (int j = first; j < last; ++j) {
        const double d = frameDistance(x, i, j);
        EXPECT_EQ(std::sqrt(out[j - first]), d) << i << " " << j;
      }
    }
    // In a given column order (CFSFDP's density order), frame j is column order[j].
    const std::vector<int> order = {36, 0, 17, 17, 5};
    const FrameDistances reordered(x, order);
    ASSERT_EQ(reordered.frames(), 5);
    for (int i = 0; i < 5; ++i) {
      reordered.euclidean(i, 0, 5, out.data());
      for (int j = 0; j < 5; ++j) EXPECT_EQ(out[j], frameDistance(x, order[i], order[j])) << i << " " << j;
    }
  }
}
