// Forward kinematics: world positions and orientations of every joint for one frame.
#pragma once
#include <vector>

#include "motionseg/model/motion.h"

namespace motionseg {

struct Pose {
  std::vector<Eigen::Vector3d> origins;          // world joint origins, file units
  std::vector<Eigen::Vector3d> tips;             // world distal ends (= origin when !hasTip)
  std::vector<Eigen::Quaterniond> orientations;  // world rotations (rest frame -> world)
};

// Fills pose for frame (0-based). Reuses pose's storage. Throws std::out_of_range for a frame
// outside [0, frameCount) (a caller's bug, not bad input).
void forwardKinematics(const Motion& motion, int frame, Pose& pose);

// Height of the rest skeleton (max - min of rest origins and tips along the axis of
// largest extent); used for automatic scale and tolerances. 0 for a skeleton without extent.
double restHeight(const Motion& motion);

}  // namespace motionseg
