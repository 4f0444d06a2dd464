// Forward kinematics on tiny hand-made skeletons whose answers can be worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "motionseg/io/asf_amc.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/kinematics.h"

using namespace motionseg;

namespace {

constexpr double kPi = 3.14159265358979323846;

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-9) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, tolerance)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

// root at (x, y, z) with rotation channels `order`; arm offset (1,0,0) rotating about
// `armChannels`; End Site (1,0,0) beyond it.
std::string armBvh(const std::string& rootChannels, const std::string& armChannels, const std::string& frame) {
  return "HIERARCHY\nROOT root\n{\n  OFFSET 0 0 0\n  CHANNELS " + rootChannels +
         "\n  JOINT arm\n  {\n    OFFSET 1 0 0\n    CHANNELS " + armChannels +
         "\n    End Site\n    {\n      OFFSET 1 0 0\n    }\n  }\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n" + frame +
         "\n";
}

}  // namespace

TEST(Kinematics, RestPoseIsTheSumOfOffsets) {
  const Motion m = parseBvh(armBvh("3 Xposition Yposition Zposition", "1 Zrotation", "5 6 7 0"), "a.bvh");
  Pose pose;
  forwardKinematics(m, 0, pose);
  expectNear(pose.origins[0], {5, 6, 7});
  expectNear(pose.origins[1], {6, 6, 7});
  expectNear(pose.tips[1], {7, 6, 7});
  expectNear(pose.tips[0], {6, 6, 7});  // the root's bone ends at its first child
  EXPECT_NEAR(pose.orientations[1].angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-15);
}

TEST(Kinematics, NinetyDegreesAboutZMovesTheChildToY) {
  // Rotating the root by +90 deg about z turns the arm from +x to +y (right-handed axes).
  const Motion m = parseBvh(armBvh("1 Zrotation", "1 Zrotation", "90 0"), "a.bvh");
  Pose pose;
  forwardKinematics(m, 0, pose);
  expectNear(pose.origins[1], {0, 1, 0});
  expectNear(pose.tips[1], {0, 2, 0});
  // A further 90 deg at the arm joint bends only its own bone: now pointing to -x.
  const Motion bent = parseBvh(armBvh("1 Zrotation", "1 Zrotation", "90 90"), "b.bvh");
  forwardKinematics(bent, 0, pose);
  expectNear(pose.origins[1], {0, 1, 0});
  expectNear(pose.tips[1], {-1, 1, 0});
}

TEST(Kinematics, ChannelOrderMatters) {
  // R = Rz(90) * Ry(90) versus Ry(90) * Rz(90) applied to the arm's tip (2, 0, 0):
  // Rz Ry (2,0,0) = Rz (0,0,-2) = (0,0,-2); Ry Rz (2,0,0) = Ry (0,2,0) = (0,2,0).
  const Motion zy = parseBvh(armBvh("2 Zrotation Yrotation", "0", "90 90"), "zy.bvh");
  const Motion yz = parseBvh(armBvh("2 Yrotation Zrotation", "0", "90 90"), "yz.bvh");
  Pose pose;
  forwardKinematics(zy, 0, pose);
  expectNear(pose.tips[1], {0, 0, -2});
  forwardKinematics(yz, 0, pose);
  expectNear(pose.tips[1], {0, 2, 0});
}

TEST(Kinematics, ParentTranslationIsInTheParentsFrame) {
  // An arm with a position channel: its translation is expressed in the rotated root frame.
  const Motion m = parseBvh(armBvh("1 Zrotation", "1 Xposition", "90 3"), "p.bvh");
  Pose pose;
  forwardKinematics(m, 0, pose);
  expectNear(pose.origins[1], {0, 3, 0});
  expectNear(pose.tips[1], {0, 4, 0});
}

TEST(Kinematics, AsfBoneRotatesAboutItsProximalEnd) {
  const char* asf =
      ":units\n angle deg\n:root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n"
      ":bonedata\n begin\n  name a\n  direction 0 1 0\n  length 2\n  axis 0 0 0 XYZ\n  dof rz\n end\n"
      " begin\n  name b\n  direction 0 1 0\n  length 1\n  axis 0 0 0 XYZ\n  dof rz\n end\n"
      ":hierarchy\n begin\n  root a\n  a b\n end\n";
  // a rotated +90 deg about z points to -x; b follows, then adds its own -90 back to +y.
  const Motion m = parseAmc(parseAsf(asf, "t.asf"), "1\nroot 1 0 0 0 0 0\na 90\nb -90\n", "t.amc");
  Pose pose;
  forwardKinematics(m, 0, pose);
  expectNear(pose.origins[1], {1, 0, 0});
  expectNear(pose.tips[1], {-1, 0, 0});
  expectNear(pose.origins[2], {-1, 0, 0});
  expectNear(pose.tips[2], {-1, 1, 0});
}

TEST(Kinematics, RestHeightAndReuseOfStorage) {
  const Motion m = parseBvh(armBvh("1 Zrotation", "1 Zrotation", "0 0"), "a.bvh");
  EXPECT_DOUBLE_EQ(restHeight(m), 2.0);  // along x, the axis of largest extent
  Pose pose;
  pose.origins.resize(10);
  forwardKinematics(m, 0, pose);
  EXPECT_EQ(pose.origins.size(), 2u);
  EXPECT_EQ(pose.tips.size(), 2u);
  EXPECT_EQ(pose.orientations.size(), 2u);
  EXPECT_THROW(forwardKinematics(m, 1, pose), std::out_of_range);
  EXPECT_THROW(forwardKinematics(m, -1, pose), std::out_of_range);
}

TEST(Kinematics, RotationsMatchTheLibraryTrigonometryClosely) {
  // The loaders build rotations with their own fixed-order sine/cosine (so native and WASM agree
  // bit for bit); it must agree with the C library to within a few ulp over the angles files use.
  std::string text =
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n}\nMOTION\nFrames: 3893\nFrame Time: 0.01\n";
  std::vector<double> angles;
  for (int i = 0; i < 3893; ++i) angles.push_back(-720.0 + 0.37 * i);
  for (double a : angles) text += std::to_string(a) + "\n";
  const Motion m = parseBvh(text, "angles.bvh");
  double worst = 0;
  for (int f = 0; f < m.frameCount; ++f) {
    const double a = std::strtod(std::to_string(angles[std::size_t(f)]).c_str(), nullptr) * (kPi / 180.0);
    const Eigen::Quaterniond& q = m.rotation(f, 0);
    worst = std::max({worst, std::abs(q.w() - std::cos(a / 2)), std::abs(q.z() - std::sin(a / 2))});
  }
  EXPECT_LT(worst, 4e-16);
}
