// BVH reader on hand-written files: structure, channel semantics, header quirks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "motionseg/error.h"
#include "motionseg/io/bvh.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/kinematics.h"

using namespace motionseg;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Root with 6 channels, a 3-channel chain of two joints ending in an End Site, and a second
// child of the root whose tip is its End Site.
const char* kTwoChains = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT Head
    {
      OFFSET 0 5 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      End Site
      {
        OFFSET 0 3 0
      }
    }
  }
  JOINT LeftUpLeg
  {
    OFFSET 2 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -8 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0083333
1 2 3 0 0 0 0 0 0 0 0 0 0 0 0
4 5 6 90 0 0 0 0 0 0 0 0 0 0 0
)";

Eigen::Quaterniond degrees(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle * kPi / 180.0, axis));
}

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-9) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, tolerance)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

}  // namespace

TEST(Bvh, ParsesHierarchyFramesAndRate) {
  const Motion m = parseBvh(kTwoChains, "two.bvh");
  EXPECT_EQ(m.format, "bvh");
  EXPECT_EQ(m.sourceName, "two.bvh");
  ASSERT_EQ(m.jointCount(), 4);
  EXPECT_EQ(m.joints[0].name, "Hips");
  EXPECT_EQ(m.joints[1].name, "Spine");
  EXPECT_EQ(m.joints[2].name, "Head");
  EXPECT_EQ(m.joints[3].name, "LeftUpLeg");
  EXPECT_EQ(m.joints[0].parent, -1);
  EXPECT_EQ(m.joints[1].parent, 0);
  EXPECT_EQ(m.joints[2].parent, 1);
  EXPECT_EQ(m.joints[3].parent, 0);
  EXPECT_EQ(m.frameCount, 2);
  EXPECT_EQ(m.fps, 120.0);  // 1/0.0083333 snapped to the integral rate
  EXPECT_EQ(m.lengthUnit, 1.0);
  EXPECT_EQ(m.rotations.size(), 8u);
  EXPECT_EQ(m.translations.size(), 8u);
  EXPECT_EQ(m.findJoint("Head"), 2);
  EXPECT_EQ(m.findJoint("head"), -1);  // exact match only
}

TEST(Bvh, TipsComeFromFirstChildOrEndSite) {
  const Motion m = parseBvh(kTwoChains, "two.bvh");
  // The root's first child is Spine: its tip is Spine's offset.
  expectNear(m.joints[0].tip, {0, 10, 0});
  EXPECT_TRUE(m.joints[0].hasTip);
  expectNear(m.joints[1].tip, {0, 5, 0});
  expectNear(m.joints[2].tip, {0, 3, 0});   // End Site
  expectNear(m.joints[3].tip, {0, -8, 0});  // End Site
  expectNear(m.joints[3].offset, {2, 0, 0});
}

TEST(Bvh, PositionChannelsReplaceOffsetAndRotationsComposeInOrder) {
  const Motion m = parseBvh(kTwoChains, "two.bvh");
  expectNear(m.translation(0, 0), {1, 2, 3});
  expectNear(m.translation(1, 0), {4, 5, 6});
  expectNear(m.translation(1, 1), {0, 10, 0});  // no position channels: the OFFSET
  EXPECT_NEAR(m.rotation(1, 0).angularDistance(degrees(90, Eigen::Vector3d::UnitZ())), 0.0, 1e-12);
  EXPECT_NEAR(m.rotation(0, 0).angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
}

TEST(Bvh, ChannelOrderIsTheCompositionOrder) {
  // Same angles, two orders: R = Rz * Rx for "Zrotation Xrotation", Rx * Rz otherwise.
  const std::string zx = R"(HIERARCHY
ROOT a
{
  OFFSET 0 0 0
  CHANNELS 2 Zrotation Xrotation
}
MOTION
Frames: 1
Frame Time: 0.01
30 60
)";
  std::string xz = zx;
  xz.replace(xz.find("Zrotation Xrotation"), 19, "Xrotation Zrotation");
  xz.replace(xz.find("30 60"), 5, "60 30");
  const Motion a = parseBvh(zx, "zx.bvh");
  const Motion b = parseBvh(xz, "xz.bvh");
  const Eigen::Quaterniond expectZX = degrees(30, Eigen::Vector3d::UnitZ()) * degrees(60, Eigen::Vector3d::UnitX());
  const Eigen::Quaterniond expectXZ = degrees(60, Eigen::Vector3d::UnitX()) * degrees(30, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(a.rotation(0, 0).angularDistance(expectZX), 0.0, 1e-12);
  EXPECT_NEAR(b.rotation(0, 0).angularDistance(expectXZ), 0.0, 1e-12);
  EXPECT_GT(a.rotation(0, 0).angularDistance(b.rotation(0, 0)), 0.1);
  EXPECT_EQ(a.fps, 100.0);
}

TEST(Bvh, RootWithoutPositionChannelsAndJointWithThem) {
  const char* text =
      "HIERARCHY\n"
      "ROOT r\n{\n OFFSET 1 2 3\n CHANNELS 3 Yrotation Xrotation Zrotation\n"
      " JOINT slider\n {\n  OFFSET 0 4 0\n  CHANNELS 4 Yposition Xrotation Yrotation Zrotation\n"
      "  End Site\n  {\n   OFFSET 0 1 0\n  }\n }\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.04\n0 0 0 7.5 0 0 0\n";
  const Motion m = parseBvh(text, "slider.bvh");
  expectNear(m.translation(0, 0), {1, 2, 3});    // the root keeps its OFFSET
  expectNear(m.translation(0, 1), {0, 7.5, 0});  // Yposition replaces y only
  EXPECT_EQ(m.fps, 25.0);
}

TEST(Bvh, CrlfTabsNamesWithSpacesAndGluedValues) {
  const std::string text =
      "HIERARCHY\r\nROOT\tHip Root\r\n{\r\n\tOFFSET\t0.0\t0.0\t0.0\r\n"
      "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\r\n"
      "\tEnd Site\r\n\t{\r\n\t\tOFFSET 0 1 0\r\n\t}\r\n}\r\nMOTION\r\nFrames:\t3\r\n"
      "Frame Time:\t.0333333\r\n1 2 3 0 0 0\r\n\t4 5 6 0 0 0\t\r\n\r\n7 8 9 0 0 0\r\n\r\n";
  const Motion m = parseBvh(text, "crlf.bvh");
  EXPECT_EQ(m.joints[0].name, "Hip Root");
  EXPECT_EQ(m.frameCount, 3);
  EXPECT_EQ(m.fps, 30.0);
  expectNear(m.translation(2, 0), {7, 8, 9});
  const Motion glued =
      parseBvh("HIERARCHY\nROOT a {\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n}\nMOTION\nFrames:2\nFrame Time:0.5\n1\n2\n",
               "glued.bvh");
  EXPECT_EQ(glued.frameCount, 2);
  EXPECT_EQ(glued.fps, 2.0);
}

TEST(Bvh, DeepHierarchy) {
  // 200 nested joints: the reader keeps its own stack, so depth is not limited by recursion.
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 3 Xposition Yposition Zposition\n";
  for (int i = 1; i < 200; ++i) text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n";
  text += "End Site\n{\nOFFSET 0 1 0\n}\n";
  for (int i = 0; i < 200; ++i) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.01\n0 0 0";
  for (int i = 1; i < 200; ++i) text += " 0";
  text += "\n";
  const Motion m = parseBvh(text, "deep.bvh");
  ASSERT_EQ(m.jointCount(), 200);
  EXPECT_EQ(m.joints[199].parent, 198);
  Pose pose;
  forwardKinematics(m, 0, pose);
  expectNear(pose.tips[199], {0, 200, 0});
}

TEST(Bvh, ZeroFramesAndNonIntegralRate) {
  const Motion m = parseBvh(
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nMOTION\nFrames: 0\nFrame Time: 0.0123\n", "empty.bvh");
  EXPECT_EQ(m.frameCount, 0);
  EXPECT_TRUE(m.rotations.empty());
  EXPECT_NEAR(m.fps, 1.0 / 0.0123, 1e-9);  // not near an integer: kept as is
  EXPECT_FALSE(m.joints[0].hasTip);
}

TEST(Bvh, LeadingByteOrderMarkIsAccepted) {
  const Motion m = parseBvh(
      "\xEF\xBB\xBFHIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.01\n90\n",
      "bom.bvh");
  EXPECT_EQ(m.frameCount, 1);
}

TEST(Bvh, NumbersAreReadExactly) {
  // The fast number path must agree with strtod, bit for bit, including long mantissas.
  const char* values[] = {"0.1",
                          "-10.2994",
                          "1.39149e-015",
                          "-8.2795950000000005",
                          "537.69600000000003",
                          "12345678.9012345678901234",
                          "999999999.99999999",
                          ".5",
                          "5.",
                          "-0",
                          "1e-300"};
  for (const char* v : values) {
    const std::string text = std::string("HIERARCHY\nROOT a\n{\nOFFSET ") + v +
                             " 0 0\nCHANNELS 1 Yposition\n}\nMOTION\nFrames: 1\nFrame Time: 1\n0\n";
    const Motion m = parseBvh(text, "n.bvh");
    EXPECT_EQ(m.joints[0].offset.x(), std::strtod(v, nullptr)) << v;
  }
}

TEST(Bvh, Latin1NamesBecomeUtf8) {
  // "Hüfte" written in Latin-1 by an old exporter; valid UTF-8 names are kept byte for byte.
  const Motion m = parseBvh(
      "HIERARCHY\nROOT H\xFC"
      "fte\n{\nOFFSET 0 0 0\nCHANNELS 0\n"
      "JOINT \xE8\x85\xB0\n{\nOFFSET 0 1 0\nCHANNELS 0\n}\n}\nMOTION\nFrames: 0\nFrame Time: 0.01\n",
      "latin1.bvh");
  EXPECT_EQ(m.joints[0].name,
            "H\xC3\xBC"
            "fte");
  EXPECT_EQ(m.joints[1].name, "\xE8\x85\xB0");
}

TEST(Bvh, MessagesEscapeControlBytes) {
  try {
    parseBvh("HIERARCHY\nROOT a\x01\x1B[31m\n{\nOFFSET 0 0 0\nCHANNELS 0\n}\nROOT b\n", "esc.bvh");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "esc.bvh:7: a second ROOT: files with several skeletons are not supported (one ROOT per file)");
  }
  try {
    parseBvh("HIERARCHY\nROOT a\x01\x1B[31m\n{\nCHANNELS 0\n}\n", "esc.bvh");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "joint a\\x01\\x1B[31m has no OFFSET");
  }
}
