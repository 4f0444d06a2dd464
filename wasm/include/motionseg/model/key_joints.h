// The paper's 12 key joints (Table 1), resolved on any supported skeleton.
// A key joint's rotation is its bone's local rotation; its position is the bone's distal end
// (Pose::tips), so ASF and BVH skeletons give the same features.
#pragma once
#include <array>
#include <string>

#include "motionseg/model/motion.h"

namespace motionseg {

constexpr int kKeyJointCount = 12;
inline constexpr std::array<const char*, kKeyJointCount> kKeyJointNames = {"lhumerus", "lradius", "lwrist", "rhumerus",
                                                                           "rradius",  "rwrist",  "lfemur", "ltibia",
                                                                           "lfoot",    "rfemur",  "rtibia", "rfoot"};

struct KeyJoints {
  std::array<int, kKeyJointCount> joint{};  // index into Motion::joints, in kKeyJointNames order
};

// By name (CMU ASF, CMU BVH, 3dsMax-friendly CMU BVH, Mixamo, ...), then by topology.
// Throws InputError naming the key joints it could not find.
KeyJoints resolveKeyJoints(const Motion& motion);

}  // namespace motionseg
