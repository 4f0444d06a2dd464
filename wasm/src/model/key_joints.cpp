// Resolving the paper's 12 key joints (upper arm, forearm, wrist; thigh, shin, foot per side).
//
// First by name, one naming scheme at a time: a scheme counts only when all 12 of its names
// are present and form proper chains (upper arm above forearm above wrist), because the same
// name means different bones in different schemes: "LeftShoulder" is the upper arm in the
// 3dsMax-friendly CMU BVH release but the clavicle in the CMU BVH and Mixamo ones.
// Then, for skeletons with unfamiliar names, by topology (see resolveByTopology).
//
// Side convention: the subject's left is +x in the rest pose (CMU, HDM05, Mixamo all agree).
#include "motionseg/model/key_joints.h"

#include <algorithm>
#include <unordered_map>
#include <vector>

#include "motionseg/error.h"
#include "motionseg/model/kinematics.h"

namespace motionseg {

namespace {

// Lower case, without a namespace prefix ("mixamorig:", "Character1|") and separators, so
// "mixamorig:Left_Arm", "left arm" and "LeftArm" compare equal.
std::string normalizeName(const std::string& name) {
  std::size_t start = name.find_last_of(":|");
  start = start == std::string::npos ? 0 : start + 1;
  std::string out;
  for (std::size_t i = start; i < name.size(); ++i) {
    char c = name[i];
    if (c == '_' || c == '-' || c == ' ' || c == '.' || c == '\t') continue;
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    out += c;
  }
  return out;
}

struct NamingScheme {
  const char* label;
  std::array<const char*, kKeyJointCount> names;  // normalised, in kKeyJointNames order
};

// Order matters only where two schemes could both match completely; the chain check rejects
// a mismatched reading of "LeftShoulder" in practice.
const NamingScheme kSchemes[] = {
    {"CMU/HDM05 ASF",
     {"lhumerus", "lradius", "lwrist", "rhumerus", "rradius", "rwrist", "lfemur", "ltibia", "lfoot", "rfemur", "rtibia",
      "rfoot"}},
    {"CMU BVH / Mixamo",
     {"leftarm", "leftforearm", "lefthand", "rightarm", "rightforearm", "righthand", "leftupleg", "leftleg", "leftfoot",
      "rightupleg", "rightleg", "rightfoot"}},
    {"3dsMax-friendly CMU BVH",
     {"leftshoulder", "leftelbow", "leftwrist", "rightshoulder", "rightelbow", "rightwrist", "lefthip", "leftknee",
      "leftankle", "righthip", "rightknee", "rightankle"}},
    {"HumanIK / Unity",
     {"leftupperarm", "leftlowerarm", "lefthand", "rightupperarm", "rightlowerarm", "righthand", "leftupperleg",
      "leftlowerleg", "leftfoot", "rightupperleg", "rightlowerleg", "rightfoot"}},
    {"Biovision",
     {"leftuparm", "leftlowarm", "lefthand", "rightuparm", "rightlowarm", "righthand", "leftupleg", "leftlowleg",
      "leftfoot", "rightupleg", "rightlowleg", "rightfoot"}},
    {"Unreal",
     {"upperarml", "lowerarml", "handl", "upperarmr", "lowerarmr", "handr", "thighl", "calfl", "footl", "thighr",
      "calfr", "footr"}},
    {"short",
     {"lshoulder", "lelbow", "lwrist", "rshoulder", "relbow", "rwrist", "lhip", "lknee", "lankle", "rhip", "rknee",
      "rankle"}},
};

bool isAncestor(const Motion& motion, int ancestor, int joint) {
  for (int j = motion.joints[std::size_t(joint)].parent; j >= 0; j = motion.joints[std::size_t(j)].parent)
    if (j == ancestor) return true;
  return false;
}

// Each limb's three joints must descend from one another (not necessarily directly: a
// skeleton may put a twist bone between them).
bool chainsValid(const Motion& motion, const KeyJoints& keys) {
  for (int limb = 0; limb < 4; ++limb) {
    const int a = keys.joint[std::size_t(limb * 3)], b = keys.joint[std::size_t(limb * 3 + 1)],
              c = keys.joint[std::size_t(limb * 3 + 2)];
    if (!isAncestor(motion, a, b) || !isAncestor(motion, b, c)) return false;
  }
  return true;
}

struct Topology {
  std::vector<std::vector<int>> children;
  std::vector<int> subtreeSize;
  std::vector<Eigen::Vector3d> origins;  // rest pose
  std::vector<double> boneLength;        // |tip|
};

Topology analyse(const Motion& motion) {
  const std::size_t n = motion.joints.size();
  Topology t;
  t.children.resize(n);
  t.subtreeSize.assign(n, 1);
  t.origins.resize(n);
  t.boneLength.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Joint& joint = motion.joints[j];
    t.origins[j] =
        joint.parent < 0 ? joint.offset : Eigen::Vector3d(t.origins[std::size_t(joint.parent)] + joint.offset);
    t.boneLength[j] = joint.hasTip ? joint.tip.norm() : 0.0;
    if (joint.parent >= 0) t.children[std::size_t(joint.parent)].push_back(int(j));
  }
  for (std::size_t j = n; j-- > 1;) {
    const int p = motion.joints[j].parent;
    if (p >= 0) t.subtreeSize[std::size_t(p)] += t.subtreeSize[j];
  }
  return t;
}

// Mean rest x of a subtree, relative to `from`: which side of the body it is on.
double meanX(const Topology& t, int top, double from) {
  double sum = 0;
  int count = 0;
  std::vector<int> stack = {top};
  while (!stack.empty()) {
    const int j = stack.back();
    stack.pop_back();
    sum += t.origins[std::size_t(j)].x() - from;
    ++count;
    for (int c : t.children[std::size_t(j)]) stack.push_back(c);
  }
  return sum / count;
}

// The main line of a limb: from top, always into the child with the largest subtree.
std::vector<int> mainChain(const Topology& t, int top) {
  std::vector<int> chain = {top};
  for (int j = top; !t.children[std::size_t(j)].empty();) {
    int best = t.children[std::size_t(j)][0];
    for (int c : t.children[std::size_t(j)])
      if (t.subtreeSize[std::size_t(c)] > t.subtreeSize[std::size_t(best)]) best = c;
    chain.push_back(best);
    j = best;
  }
  return chain;
}

// Walks down single-child joints to the first joint with at least minChildren children.
int firstBranch(const Topology& t, int from, std::size_t minChildren) {
  for (int j = from;;) {
    if (t.children[std::size_t(j)].size() >= minChildren) return j;
    if (t.children[std::size_t(j)].size() != 1) return -1;
    j = t.children[std::size_t(j)][0];
  }
}

// Splits a branch joint's children into the one with the largest mean x (left) and the one with
// the smallest (right); false unless they lie on opposite sides.
bool pickSides(const Topology& t, int branch, const std::vector<int>& candidates, int& left, int& right) {
  if (candidates.size() < 2) return false;
  const double x0 = t.origins[std::size_t(branch)].x();
  left = right = candidates[0];
  double maxX = meanX(t, left, x0), minX = maxX;
  for (int c : candidates) {
    const double x = meanX(t, c, x0);
    if (x > maxX) maxX = x, left = c;
    if (x < minX) minX = x, right = c;
  }
  return maxX > 0 && minX < 0 && left != right;
}

// Legs: thigh and shin are the two longest consecutive bones of the leg chain (a short hip
// bone, when present, comes first); the foot is the next joint.
bool pickLeg(const Topology& t, int top, int out[3]) {
  const std::vector<int> chain = mainChain(t, top);
  if (chain.size() < 3) return false;
  std::size_t best = 0;
  double bestSum = -1;
  for (std::size_t i = 0; i + 2 < chain.size(); ++i) {
    const double sum = t.boneLength[std::size_t(chain[i])] + t.boneLength[std::size_t(chain[i + 1])];
    if (sum > bestSum) bestSum = sum, best = i;
  }
  for (int k = 0; k < 3; ++k) out[k] = chain[best + std::size_t(k)];
  return true;
}

// Arms: bone lengths do not work (a CMU clavicle is longer than its radius), so the upper arm
// is the first joint of the arm chain that sits clearly out to the side of the chest branch:
// a clavicle/collar starts at the chest, the shoulder joint at the end of it.
bool pickArm(const Topology& t, int chest, int top, double lateralMin, int out[3]) {
  const std::vector<int> chain = mainChain(t, top);
  const double x0 = t.origins[std::size_t(chest)].x();
  for (std::size_t i = 0; i + 2 < chain.size(); ++i) {
    if (std::abs(t.origins[std::size_t(chain[i])].x() - x0) >= lateralMin) {
      for (int k = 0; k < 3; ++k) out[k] = chain[i + std::size_t(k)];
      return true;
    }
  }
  return false;
}

// By topology: the first branch below the root is the pelvis (two legs and the spine, the
// spine being the largest subtree); the first joint of the spine with three or more children
// is the chest (neck and two arms). Sides by rest x.
bool resolveByTopology(const Motion& motion, KeyJoints& keys, std::string& why) {
  if (motion.joints.empty()) {
    why = "the skeleton has no joints";
    return false;
  }
  const Topology t = analyse(motion);
  const int pelvis = firstBranch(t, 0, 2);
  if (pelvis < 0) {
    why = "no joint below the root branches into legs and spine";
    return false;
  }
  const std::vector<int>& pelvisChildren = t.children[std::size_t(pelvis)];
  int spine = pelvisChildren[0];
  for (int c : pelvisChildren)
    if (t.subtreeSize[std::size_t(c)] > t.subtreeSize[std::size_t(spine)]) spine = c;
  std::vector<int> legs;
  for (int c : pelvisChildren)
    if (c != spine) legs.push_back(c);
  int legBranch = pelvis;
  if (legs.size() == 1) {  // legs hang from a separate pelvis bone below the root
    legBranch = firstBranch(t, legs[0], 2);
    if (legBranch < 0) {
      why = "found one leg subtree but it does not branch into two legs";
      return false;
    }
    legs = t.children[std::size_t(legBranch)];
  }
  int leftLeg, rightLeg;
  if (!pickSides(t, legBranch, legs, leftLeg, rightLeg)) {
    why = "no pair of legs on opposite sides (x) of the pelvis";
    return false;
  }
  const int chest = firstBranch(t, spine, 3);
  if (chest < 0) {
    why = "no chest joint (three or more children) on the spine";
    return false;
  }
  int leftArm, rightArm;
  if (!pickSides(t, chest, t.children[std::size_t(chest)], leftArm, rightArm)) {
    why = "no pair of arms on opposite sides (x) of the chest";
    return false;
  }
  const double height = restHeight(motion);
  int out[3];
  const double lateralMin = 0.05 * height;
  if (!pickArm(t, chest, leftArm, lateralMin, out)) {
    why = "the left arm chain is shorter than three joints";
    return false;
  }
  std::copy(out, out + 3, keys.joint.begin());
  if (!pickArm(t, chest, rightArm, lateralMin, out)) {
    why = "the right arm chain is shorter than three joints";
    return false;
  }
  std::copy(out, out + 3, keys.joint.begin() + 3);
  if (!pickLeg(t, leftLeg, out)) {
    why = "the left leg chain is shorter than three joints";
    return false;
  }
  std::copy(out, out + 3, keys.joint.begin() + 6);
  if (!pickLeg(t, rightLeg, out)) {
    why = "the right leg chain is shorter than three joints";
    return false;
  }
  std::copy(out, out + 3, keys.joint.begin() + 9);
  if (!chainsValid(motion, keys)) {
    why = "the limb chains found are inconsistent";
    return false;
  }
  return true;
}

}  // namespace

KeyJoints resolveKeyJoints(const Motion& motion) {
  std::unordered_map<std::string, int> byName;
  for (std::size_t j = 0; j < motion.joints.size(); ++j)
    byName.emplace(normalizeName(motion.joints[j].name), int(j));  // first of duplicates wins

  const NamingScheme* closest = nullptr;
  int closestFound = -1;
  std::string closestMissing;
  for (const NamingScheme& scheme : kSchemes) {
    KeyJoints keys;
    int found = 0;
    std::string missing;
    for (int k = 0; k < kKeyJointCount; ++k) {
      auto it = byName.find(scheme.names[std::size_t(k)]);
      if (it == byName.end()) {
        if (!missing.empty()) missing += ", ";
        missing += kKeyJointNames[std::size_t(k)];
        keys.joint[std::size_t(k)] = -1;
      } else {
        keys.joint[std::size_t(k)] = it->second;
        ++found;
      }
    }
    if (found == kKeyJointCount && chainsValid(motion, keys)) return keys;
    if (found > closestFound) closestFound = found, closest = &scheme, closestMissing = missing;
  }

  KeyJoints keys;
  std::string why;
  if (resolveByTopology(motion, keys, why)) return keys;

  std::string message = "cannot find the key joints: ";
  if (closestFound > 0 && !closestMissing.empty())
    message += "no " + std::string(closest->label) + " joint for " + closestMissing;
  else if (closestFound > 0)
    message += "the " + std::string(closest->label) + " names do not form arm and leg chains";
  else
    message += "no joint names of a known skeleton (CMU, HDM05, Mixamo, 3dsMax BVH)";
  message += "; by topology: " + why;
  throw InputError(motion.sourceName, 0, message);
}

}  // namespace motionseg
