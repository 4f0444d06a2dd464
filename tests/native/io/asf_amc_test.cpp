// ASF/AMC reader on hand-written files: sections, axis orders, dof subsets, limits, AMC
// frames, angle units, and the Acclaim rotation convention L = C * M * C^-1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "motionseg/error.h"
#include "motionseg/io/asf_amc.h"
#include "motionseg/io/motion_io.h"
#include "motionseg/model/kinematics.h"

using namespace motionseg;

namespace {

constexpr double kPi = 3.14159265358979323846;

// root -> up (along +y, length 2) -> side (along +x, length 1, axis rotated 90 deg about z)
//      -> leg (along -y, length 3, translation and length dofs)
const char* kAsf = R"(# hand-written test skeleton
:version 1.10
:name test
:units
  mass 1.0
  length 0.45
  angle deg
:documentation
  free text: begin end :not-a-section-keyword-here
:root
   order TX TY TZ RX RY RZ
   axis XYZ
   position 0 0 0
   orientation 0 0 0
:bonedata
  begin
     id 1
     name up
     direction 0 1 0
     length 2
     axis 0 0 0  XYZ
    dof rx ry rz
    limits (-160.0 20.0)
           (-70.0 70.0)
           (-inf inf)
  end
  begin
     id 2
     name side
     direction 1 0 0
     length 1
     axis 0 0 90 zyx
    dof rx
    limits (-10.0 170.0)
  end
  begin
     id 3
     name leg
     direction 0 -2 0
     length 3
     axis 0 0 0 XYZ
    dof tx rz l
    limits (-1 1) (-90 90)
           (0 10)
  end
:hierarchy
  begin
    root up leg
    up side
  end
)";

Eigen::Quaterniond rot(double degrees, int axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kPi / 180.0, Eigen::Vector3d::Unit(axis)));
}

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance = 1e-9) {
  EXPECT_NEAR((actual - expected).norm(), 0.0, tolerance)
      << "actual " << actual.transpose() << " expected " << expected.transpose();
}

}  // namespace

TEST(AsfAmc, BuildsSkeletonInHierarchyOrder) {
  const AsfHandle asf = parseAsf(kAsf, "test.asf");
  const Motion m = parseAmc(asf, ":FULLY-SPECIFIED\n:DEGREES\n1\nroot 0 0 0 0 0 0\n", "one.amc");
  EXPECT_EQ(m.format, "asf/amc");
  EXPECT_EQ(m.sourceName, "one.amc");
  ASSERT_EQ(m.jointCount(), 4);
  EXPECT_EQ(m.joints[0].name, "root");
  EXPECT_EQ(m.joints[1].name, "up");
  EXPECT_EQ(m.joints[2].name, "side");  // depth first: up's child before root's next child
  EXPECT_EQ(m.joints[3].name, "leg");
  EXPECT_EQ(m.joints[2].parent, 1);
  EXPECT_EQ(m.joints[3].parent, 0);
  EXPECT_EQ(m.lengthUnit, 0.45);
  EXPECT_EQ(m.fps, 120.0);
  EXPECT_FALSE(m.joints[0].hasTip);
  // Offsets: the parent's direction * length; the root's children start at the root.
  expectNear(m.joints[1].offset, {0, 0, 0});
  expectNear(m.joints[2].offset, {0, 2, 0});
  expectNear(m.joints[3].offset, {0, 0, 0});
  // Tips: the unit direction * length (the direction "0 -2 0" is normalised).
  expectNear(m.joints[1].tip, {0, 2, 0});
  expectNear(m.joints[2].tip, {1, 0, 0});
  expectNear(m.joints[3].tip, {0, -3, 0});
  EXPECT_DOUBLE_EQ(restHeight(m), 5.0);
}

TEST(AsfAmc, RotationIsAxisConjugatedDofRotation) {
  const AsfHandle asf = parseAsf(kAsf, "test.asf");
  const Motion m = parseAmc(asf,
                            "1\n"
                            "root 1 2 3 10 20 30\n"
                            "up 5 -40 400\n"
                            "side 90\n"
                            "leg 0.5 45 9\n",
                            "f.amc");
  // Root: translation = position + (TX,TY,TZ); rotation M = Rz*Ry*Rx (first listed first).
  expectNear(m.translation(0, 0), {1, 2, 3});
  EXPECT_NEAR(m.rotation(0, 0).angularDistance(rot(30, 2) * rot(20, 1) * rot(10, 0)), 0.0, 1e-12);
  // Angles beyond 360 are plain angles.
  EXPECT_NEAR(m.rotation(0, 1).angularDistance(rot(400, 2) * rot(-40, 1) * rot(5, 0)), 0.0, 1e-12);
  // side: C = Rz(90) (order zyx: z applied first, x and y are 0), M = Rx(90): L = C M C^-1,
  // which is a rotation of 90 degrees about C's x axis, i.e. world +y.
  EXPECT_NEAR(m.rotation(0, 2).angularDistance(rot(90, 1)), 0.0, 1e-12);
  // leg: tx moves the bone along its (identity) axis; the length dof is read and ignored.
  expectNear(m.translation(0, 3), {0.5, 0, 0});
  EXPECT_NEAR(m.rotation(0, 3).angularDistance(rot(45, 2)), 0.0, 1e-12);

  Pose pose;
  forwardKinematics(m, 0, pose);
  // Every bone keeps its length in every pose.
  for (int j = 1; j < m.jointCount(); ++j)
    EXPECT_NEAR((pose.tips[std::size_t(j)] - pose.origins[std::size_t(j)]).norm(), m.joints[std::size_t(j)].tip.norm(),
                1e-12);
}

TEST(AsfAmc, AxisOrderXyzMeansXFirst) {
  // axis 90 90 0 XYZ: C = Ry(90) * Rx(90); with order ZYX it would be Rx(90) * Ry(90).
  std::string asf = kAsf;
  asf.replace(asf.find("axis 0 0 90 zyx"), 15, "axis 90 90 0 XYZ");
  const Motion m = parseAmc(parseAsf(asf, "t.asf"), "1\nside 30\n", "a.amc");
  const Eigen::Quaterniond c = rot(90, 1) * rot(90, 0);
  const Eigen::Quaterniond expected = c * rot(30, 0) * c.conjugate();
  EXPECT_NEAR(m.rotation(0, 2).angularDistance(expected), 0.0, 1e-12);
  asf.replace(asf.find("axis 90 90 0 XYZ"), 16, "axis 90 90 0 ZYX");
  const Motion n = parseAmc(parseAsf(asf, "t.asf"), "1\nside 30\n", "a.amc");
  const Eigen::Quaterniond c2 = rot(90, 0) * rot(90, 1);
  EXPECT_NEAR(n.rotation(0, 2).angularDistance(c2 * rot(30, 0) * c2.conjugate()), 0.0, 1e-12);
  EXPECT_GT(m.rotation(0, 2).angularDistance(n.rotation(0, 2)), 0.1);
}

TEST(AsfAmc, MissingBonesAreIdentityAndFramesCount) {
  const AsfHandle asf = parseAsf(kAsf, "test.asf");
  const Motion m = parseAmc(asf, "1\nup 0 0 90\n2\n3\nroot 0 0 0 0 0 0\nup 0 0 0\nside 0\nleg 0 0 0\n", "m.amc");
  EXPECT_EQ(m.frameCount, 3);
  EXPECT_NEAR(m.rotation(0, 1).angularDistance(rot(90, 2)), 0.0, 1e-12);
  // Frame 2 lists no bone at all: everything at rest, the root at its position.
  for (int j = 0; j < m.jointCount(); ++j)
    EXPECT_NEAR(m.rotation(1, j).angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  expectNear(m.translation(1, 0), {0, 0, 0});
  expectNear(m.translation(1, 2), {0, 2, 0});
}

TEST(AsfAmc, RadiansInAsfAndAmc) {
  std::string asf = kAsf;
  asf.replace(asf.find("angle deg"), 9, "angle rad");
  asf.replace(asf.find("axis 0 0 90 zyx"), 15, "axis 0 0 1.5707963267948966 zyx");
  const AsfHandle handle = parseAsf(asf, "rad.asf");
  // No unit in the AMC: the ASF's applies.
  const Motion a = parseAmc(handle, "1\nside 1.5707963267948966\n", "a.amc");
  EXPECT_NEAR(a.rotation(0, 2).angularDistance(rot(90, 1)), 0.0, 1e-12);
  // :DEGREES in the AMC overrides it for the AMC values (the ASF axis stays in radians).
  const Motion b = parseAmc(handle, ":DEGREES\n1\nside 90\n", "b.amc");
  EXPECT_NEAR(b.rotation(0, 2).angularDistance(rot(90, 1)), 0.0, 1e-12);
  const Motion c = parseAmc(parseAsf(kAsf, "deg.asf"), ":RADIANS\n1\nside 1.5707963267948966\n", "c.amc");
  EXPECT_NEAR(c.rotation(0, 2).angularDistance(rot(90, 1)), 0.0, 1e-12);
}

TEST(AsfAmc, OneAsfManyAmcAndHeaderQuirks) {
  // Lower-case keywords and order as Tido's writer (HDM05) emits them, CRLF, Latin-1 comments.
  std::string asf = kAsf;
  asf.replace(asf.find("order TX TY TZ RX RY RZ"), 23, "order tx ty tz rx ry rz");
  std::string crlf;
  for (char c : asf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  asf = crlf;
  const AsfHandle handle = parseAsf(asf, "crlf.asf");
  const std::string amc =
      "# AMC file generated by Tido's AMC writer\r\n"
      "# Corresponding ASF file: S:\\data\\bj\xF6rn\\bjorn.asf\r\n"
      "# Number of frames: 2\r\n# Sampling rate: 60\r\n:fully-specified\r\n:degrees\r\n"
      "1\r\nroot 0 0 0 0 0 0\r\nup 0 0 0\r\n2\r\nroot 0 1 0 0 0 0\r\n";
  const Motion first = parseAmc(handle, amc, "one.amc");
  const Motion second = parseAmc(handle, "1\nroot 5 5 5 0 0 0\n", "two.amc");
  EXPECT_EQ(first.frameCount, 2);
  EXPECT_EQ(first.fps, 60.0);  // from the "Sampling rate" comment
  EXPECT_EQ(second.frameCount, 1);
  EXPECT_EQ(second.fps, 120.0);
  expectNear(first.translation(1, 0), {0, 1, 0});
  expectNear(second.translation(0, 0), {5, 5, 5});
}

TEST(AsfAmc, RootOrderAndPositionAndOrientation) {
  std::string asf = kAsf;
  asf.replace(asf.find("order TX TY TZ RX RY RZ"), 23, "order RZ TX TY TZ");
  asf.replace(asf.find("position 0 0 0"), 14, "position 10 0 0");
  asf.replace(asf.find("orientation 0 0 0"), 17, "orientation 90 0 0");
  const Motion m = parseAmc(parseAsf(asf, "o.asf"), "1\nroot 30 1 2 3\n", "o.amc");
  expectNear(m.translation(0, 0), {11, 2, 3});
  const Eigen::Quaterniond c = rot(90, 0);
  EXPECT_NEAR(m.rotation(0, 0).angularDistance(c * rot(30, 2) * c.conjugate()), 0.0, 1e-12);
  expectNear(m.joints[0].offset, {10, 0, 0});
}

TEST(AsfAmc, Latin1BoneNamesMatchTheirAmcLines) {
  std::string asf = kAsf;
  asf.replace(asf.find("name side"), 9, "name s\xE9te");
  asf.replace(asf.find("up side"), 7, "up s\xE9te");
  const Motion m = parseAmc(parseAsf(asf, "l.asf"), "1\ns\xE9te 90\n", "l.amc");
  EXPECT_EQ(m.joints[2].name, "s\xC3\xA9te");
  EXPECT_NEAR(m.rotation(0, 2).angularDistance(Eigen::Quaterniond::Identity()), kPi / 2, 1e-12);
}

// A UTF-8 byte-order mark is invisible in editors; BVH and CSV accepted it, ASF and AMC now too.
TEST(AsfAmc, ByteOrderMarkIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  const AsfHandle asf = parseAsf(bom + kAsf, "test.asf");
  const std::string amc = ":FULLY-SPECIFIED\n:DEGREES\n1\nup 0 0 90\n2\n";
  const Motion plain = parseAmc(asf, amc, "m.amc");
  const Motion marked = parseAmc(asf, bom + amc, "m.amc");
  EXPECT_EQ(marked.frameCount, 2);
  EXPECT_NEAR(marked.rotation(0, 1).angularDistance(plain.rotation(0, 1)), 0.0, 1e-15);
  const Motion loaded = loadMotion(bom + amc, "m.amc", bom + kAsf, "test.asf");
  EXPECT_EQ(loaded.frameCount, 2);
}
