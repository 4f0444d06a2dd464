// Key-joint resolution on synthetic skeletons: each naming scheme, the LeftShoulder
// ambiguity, the topology fallback and the error for skeletons without limbs.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "motionseg/error.h"
#include "motionseg/model/key_joints.h"
#include "motionseg/model/motion.h"

using namespace motionseg;

namespace {

struct Bone {
  std::string name;
  std::string parent;
  Eigen::Vector3d offset;
};

// A Motion from (name, parent, offset) rows; tips are the first child's offset as in BVH.
Motion skeleton(const std::vector<Bone>& bones) {
  Motion m;
  m.format = "bvh";
  m.sourceName = "synthetic.bvh";
  for (const Bone& b : bones) {
    Joint j;
    j.name = b.name;
    j.parent = b.parent.empty() ? -1 : m.findJoint(b.parent);
    j.offset = b.offset;
    m.joints.push_back(j);
  }
  for (std::size_t i = 1; i < m.joints.size(); ++i) {
    Joint& parent = m.joints[std::size_t(m.joints[i].parent)];
    if (!parent.hasTip) parent.tip = m.joints[i].offset, parent.hasTip = true;
  }
  return m;
}

// A humanoid with a collar on each arm and a short hip bone on each leg, named by `names`:
// {hips, lhip, lthigh, lshin, lfoot, ltoe, spine, chest, neck, lcollar, lupper, lfore, lhand,
//  lfinger} and the right-side counterparts derived by replacing "Left" with "Right" and
// "left"/"l" prefixes as given in rightNames.
Motion humanoid(const std::vector<std::string>& n) {
  // n: hips, spine, chest, neck, head, then per side (L then R): collar, upper, fore, hand,
  // finger, hip, thigh, shin, foot, toe  -> 5 + 2 * 10 = 25 names.
  std::vector<Bone> bones = {{n[0], "", {0, 10, 0}},
                             {n[1], n[0], {0, 1, 0}},
                             {n[2], n[1], {0, 3, 0}},
                             {n[3], n[2], {0, 3, 0}},
                             {n[4], n[3], {0, 1, 0}}};
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? 1.0 : -1.0;  // left is +x
    const auto& k = [&](int i) { return n[std::size_t(5 + side * 10 + i)]; };
    bones.push_back({k(0), n[2], {s * 0.2, 2.8, 0}});
    bones.push_back({k(1), k(0), {s * 1.5, 0, 0}});
    bones.push_back({k(2), k(1), {s * 2.8, 0, 0}});
    bones.push_back({k(3), k(2), {s * 2.5, 0, 0}});
    bones.push_back({k(4), k(3), {s * 0.8, 0, 0}});
    bones.push_back({k(5), n[0], {s * 0.3, -0.5, 0}});
    bones.push_back({k(6), k(5), {s * 0.7, -0.3, 0}});
    bones.push_back({k(7), k(6), {0, -4.2, 0}});
    bones.push_back({k(8), k(7), {0, -4.0, 0}});
    bones.push_back({k(9), k(8), {0, -0.5, 1.0}});
  }
  return skeleton(bones);
}

std::vector<std::string> names(const std::string& prefix, const std::vector<std::string>& trunk,
                               const std::vector<std::string>& left, const std::vector<std::string>& right) {
  std::vector<std::string> out;
  for (const auto& t : trunk) out.push_back(prefix + t);
  for (const auto& l : left) out.push_back(prefix + l);
  for (const auto& r : right) out.push_back(prefix + r);
  return out;
}

std::string keyName(const Motion& m, const KeyJoints& keys, int k) {
  return m.joints[std::size_t(keys.joint[std::size_t(k)])].name;
}

}  // namespace

TEST(KeyJoints, CmuBvhAndMixamoLeftShoulderIsTheClavicle) {
  const Motion m = humanoid(names("mixamorig:", {"Hips", "Spine", "Spine1", "Neck", "Head"},
                                  {"LeftShoulder", "LeftArm", "LeftForeArm", "LeftHand", "LeftHandIndex1", "LHipJoint",
                                   "LeftUpLeg", "LeftLeg", "LeftFoot", "LeftToeBase"},
                                  {"RightShoulder", "RightArm", "RightForeArm", "RightHand", "RightHandIndex1",
                                   "RHipJoint", "RightUpLeg", "RightLeg", "RightFoot", "RightToeBase"}));
  const KeyJoints keys = resolveKeyJoints(m);
  EXPECT_EQ(keyName(m, keys, 0), "mixamorig:LeftArm");
  EXPECT_EQ(keyName(m, keys, 1), "mixamorig:LeftForeArm");
  EXPECT_EQ(keyName(m, keys, 2), "mixamorig:LeftHand");
  EXPECT_EQ(keyName(m, keys, 5), "mixamorig:RightHand");
  EXPECT_EQ(keyName(m, keys, 6), "mixamorig:LeftUpLeg");
  EXPECT_EQ(keyName(m, keys, 11), "mixamorig:RightFoot");
}

TEST(KeyJoints, ThreeDsMaxLeftShoulderIsTheUpperArm) {
  const Motion m = humanoid(names("", {"Hips", "Chest", "Chest2", "Neck", "Head"},
                                  {"LeftCollar", "LeftShoulder", "LeftElbow", "LeftWrist", "lhand", "LHipJoint",
                                   "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe"},
                                  {"RightCollar", "RightShoulder", "RightElbow", "RightWrist", "rhand", "RHipJoint",
                                   "RightHip", "RightKnee", "RightAnkle", "RightToe"}));
  const KeyJoints keys = resolveKeyJoints(m);
  EXPECT_EQ(keyName(m, keys, 0), "LeftShoulder");
  EXPECT_EQ(keyName(m, keys, 1), "LeftElbow");
  EXPECT_EQ(keyName(m, keys, 2), "LeftWrist");
  EXPECT_EQ(keyName(m, keys, 6), "LeftHip");
  EXPECT_EQ(keyName(m, keys, 8), "LeftAnkle");
  EXPECT_EQ(keyName(m, keys, 9), "RightHip");
}

TEST(KeyJoints, CmuAsfNamesAndLooseMatching) {
  const Motion m = humanoid(names(
      "", {"root", "lowerback", "thorax", "lowerneck", "head"},
      {"lclavicle", "LHumerus", "l_radius", "L-Wrist", "lhand", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes"},
      {"rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rhipjoint", "rfemur", "rtibia", "rfoot", "rtoes"}));
  const KeyJoints keys = resolveKeyJoints(m);
  EXPECT_EQ(keyName(m, keys, 0), "LHumerus");
  EXPECT_EQ(keyName(m, keys, 1), "l_radius");
  EXPECT_EQ(keyName(m, keys, 2), "L-Wrist");
  EXPECT_EQ(keyName(m, keys, 7), "ltibia");
}

TEST(KeyJoints, TopologyFallbackAgreesWithTheAnatomy) {
  // Names of no known scheme: upper arm after the collar, thigh after the short hip bone.
  std::vector<std::string> n = {"b0", "b1", "b2", "b3", "b4"};
  for (int i = 0; i < 20; ++i) n.push_back("x" + std::to_string(i));
  const Motion m = humanoid(n);
  const KeyJoints keys = resolveKeyJoints(m);
  const char* expected[12] = {"x1", "x2", "x3", "x11", "x12", "x13", "x6", "x7", "x8", "x16", "x17", "x18"};
  for (int k = 0; k < kKeyJointCount; ++k)
    EXPECT_EQ(keyName(m, keys, k), expected[k]) << kKeyJointNames[std::size_t(k)];
}

TEST(KeyJoints, IncompleteSchemeFallsBackToTopology) {
  // CMU names with the left wrist renamed: the name scheme is incomplete, topology decides.
  const Motion m = humanoid(names(
      "", {"root", "lowerback", "thorax", "lowerneck", "head"},
      {"lclavicle", "lhumerus", "lradius", "carpus", "lhand", "lhipjoint", "lfemur", "ltibia", "lfoot", "ltoes"},
      {"rclavicle", "rhumerus", "rradius", "rwrist", "rhand", "rhipjoint", "rfemur", "rtibia", "rfoot", "rtoes"}));
  const KeyJoints keys = resolveKeyJoints(m);
  EXPECT_EQ(keyName(m, keys, 2), "carpus");
  EXPECT_EQ(keyName(m, keys, 0), "lhumerus");
}

TEST(KeyJoints, NoLimbsIsAnErrorNamingTheMissingJoints) {
  const Motion m = skeleton({{"root", "", {0, 0, 0}}, {"lhumerus", "root", {1, 0, 0}}, {"a", "lhumerus", {1, 0, 0}}});
  try {
    resolveKeyJoints(m);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "synthetic.bvh");
    EXPECT_EQ(e.line(), 0);
    const std::string message = e.message();
    EXPECT_NE(message.find("lradius"), std::string::npos) << message;
    EXPECT_NE(message.find("rfoot"), std::string::npos) << message;
    EXPECT_EQ(message.find("lhumerus,"), std::string::npos) << message;  // that one was found
    EXPECT_NE(message.find("topology"), std::string::npos) << message;
  }
}

TEST(KeyJoints, NamesThatDoNotFormChainsAreRejected) {
  // All 12 CMU names exist but as siblings of the root: not chains, and no topology either.
  std::vector<Bone> bones = {{"root", "", {0, 0, 0}}};
  for (const char* name : kKeyJointNames) bones.push_back({name, "root", {0, 1, 0}});
  EXPECT_THROW(resolveKeyJoints(skeleton(bones)), InputError);
}
