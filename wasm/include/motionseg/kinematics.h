// Forward kinematics: world positions and orientations of every joint for one frame.
#pragma once
#include <vector>

#include "motionseg/motion.h"

namespace motionseg {

struct Pose {
  std::vector<Eigen::Vector3d> origins;          // world joint origins, file units
  std::vector<Eigen::Vector3d> tips;             // world distal ends (= origin when !hasTip)
  std::vector<Eigen::Quaterniond> orientations;  // world rotations (rest frame -> world)
};

// Fills pose for frame (0-based). Reuses pose's storage.
void forwardKinematics(const Motion& motion, int frame, Pose& pose);

// Height of the rest skeleton (max - min of rest origins and tips along the axis of
// largest extent); used for automatic scale and tolerances.
double restHeight(const Motion& motion);

}  // namespace motionseg
